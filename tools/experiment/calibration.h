// `vfsim calibrate`: fits declared scenario knobs to target errors with a
// derivative-free optimiser (NLopt: BOBYQA or Nelder-Mead), running the runs
// of each evaluation in parallel; the file it reads is calibration_file.h.
// The fit is written as a file the scenarios read (`calibration: {file,
// experiment}`; tools/scenario/fit_file.h).
#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "tools/experiment/calibration_file.h"
#include "tools/experiment/sensitivity.h"

namespace vfsim {

struct TargetResult {
  CalibrationTarget target;
  double sim = 0;       // mean over the seeds
  double sim_std = 0;   // their standard deviation
  bool completed = true;
};

struct CalibrationResult {
  std::vector<FitParameter> parameters;
  std::vector<double> values;  // per parameter, as applied (integers rounded)
  std::vector<std::string> at_bound;  // per parameter: "" or "min" / "max" (within 2 % of its range)
  std::vector<double> bound_effect;   // per parameter at a bound: BoundEffects'; -1 elsewhere
  double objective = 0;
  int evaluations = 0;
  std::string stop_reason;
  std::vector<TargetResult> targets, checks;
  std::vector<SensitivityCell> sensitivity;  // knob by knob, cell by cell
};

// Whether a fitted value lies within 2 % of its range of a bound: "min",
// "max" or "". A knob at its bound says one of two things: the model cannot
// reach the rows inside its range (a mechanism is missing, or is not needed,
// at a zero), or the rows do not depend on it and nothing held it anywhere.
std::string AtBound(const CalibrationKnob& knob, double value);

// Tells those two apart: for each value at its bound (at_bound[i] "min" or
// "max"), the largest relative change of a target, |ln(sim there / sim at
// values)|, with that value stepped a tenth of its range inward (an integer
// knob at least one whole step) and the others held (capped at 100; 100 where a target is 0 on one side only);
// -1 for a value not at a bound. Below kUnidentifiedAtBound the rows do not
// identify the value.
std::vector<double> BoundEffects(const Calibration& c, const std::vector<double>& values,
                                 const std::vector<std::string>& at_bound, int jobs,
                                 const std::atomic<bool>* stop);
constexpr double kUnidentifiedAtBound = 0.01;
// Whether a probed value at its bound is unidentified (BoundEffects' result,
// or fit.yaml's moves_targets_by; -1, not probed, is not).
inline bool UnidentifiedAtBound(double moves_targets_by) {
  return moves_targets_by >= 0 && moves_targets_by < kUnidentifiedAtBound;
}

// Fits c with `jobs` threads per evaluation and writes into out_dir:
// fit.yaml (the values, the residuals of targets and checks, the command),
// evaluations.csv (every point, its objective and each target's value) and
// objective.png (the objective against the evaluation; skipped, with a
// RenderError after everything else is written, where OSMesa is missing);
// with a `sensitivity` block also sensitivity.csv and sensitivity.png (a heat
// map), and the cells' sensitivities in fit.yaml. A file without knobs and
// with a sensitivity block fits nothing: it measures at the scenarios' values.
// `write_output`: also write fit.yaml to c.output. Objective: the weighted
// sum of squared log ratios sim/target.
CalibrationResult RunCalibration(const Calibration& c, int jobs, const std::string& out_dir, bool write_output,
                                 const std::string& command, std::ostream& log, const std::atomic<bool>* stop);

}  // namespace vfsim
