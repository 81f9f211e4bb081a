// The sensitivity of a calibration's cells (its targets and checks) to
// values a reader could doubt: for each value and cell, d ln(cell) / d ln(value)
// by central differences about the cell's own value, with the seeds held, so
// that the difference is the value's and not the noise's. Run by `vfsim
// calibrate` after the fit; drawn as a heat map.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "sim/robot_model.h"
#include "tools/experiment/calibration_file.h"
#include "tools/scenario/fit_file.h"

namespace vfsim {

// One cell's response to one sensitivity value.
struct SensitivityCell {
  std::string key;
  CalibrationTarget cell;      // its experiment, scenario, name and metric
  double value = 0;            // the cell's own value of the key (its scenario's, after the fit)
  double minus = 0, plus = 0;  // the values run (minus == value for a one-sided step)
  double cell_minus = 0, cell_plus = 0;  // the cell's means over the seeds there
  double elasticity = 0;       // d ln(cell) / d ln(value); for a one-sided step from 0, ln(plus run / 0 run)
  std::string how;             // "central", "from 0" (one-sided, absolute step), or why not measured
};

// The --set assignments that put a run of `experiment` with `seed` at the
// fit (the fixed values, the fitted ones, the seed).
using FitSets = std::function<std::vector<std::string>(const std::string& experiment, std::uint64_t seed)>;

// Every cell of c (targets, then checks) against every sensitivity knob;
// runs 2 x cells' scenarios x seeds per knob, `jobs` at a time.
std::vector<SensitivityCell> MeasureSensitivity(const Calibration& c, const FitSets& sets, int jobs,
                                                const std::atomic<bool>* stop, std::ostream& log);

// The cells' sensitivities a fit file holds (its `sensitivity` list).
std::vector<SensitivityCell> SensitivityOf(const FitFile& fit);

// sensitivity.csv: a line per knob and cell.
void WriteSensitivityCsv(const std::string& path, const std::vector<SensitivityCell>& cells);

// The heat map: a row per knob, a column per cell, d ln(cell) / d ln(knob)
// as colour (blue falling, red rising, full at +-2) and number; `robot`: any
// model, for the renderer's context (the map draws no scene). RenderError if
// this machine cannot render.
void DrawSensitivityMap(const std::string& png, const std::string& title, const std::vector<SensitivityCell>& cells,
                        const RobotModel& robot);

}  // namespace vfsim
