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
#include "tools/experiment/calibration.h"
#include "tools/scenario/fit_file.h"

namespace vfsim {

// The --set assignments that put a run of `experiment` with `seed` at the
// fit (the fixed values, the fitted ones, the seed).
using FitSets = std::function<std::vector<std::string>(const std::string& experiment, std::uint64_t seed)>;

// The cell's own value of a dotted key in its resolved scenario. InputError
// naming the key if it is not a number there.
double ScenarioValue(const std::string& scenario, const std::string& name, const std::vector<std::string>& sets,
                     const std::string& key);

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
