// `vfsim calibrate`: fits declared scenario knobs to target errors with a
// derivative-free optimiser (NLopt: BOBYQA or Nelder-Mead), running the runs
// of each evaluation in parallel. A calibration file (YAML, checked like a
// scenario: file:line: key: what (allowed: ...)) declares
//   fixed    scenario keys set from published data, for every experiment;
//   knobs    scenario keys with bounds and a start, each shared by all
//            experiments or fitted once per experiment;
//   targets  mean errors of named scenario variants, with weights;
//   checks   the same, evaluated at the fit but not fitted (cross-checks);
//   seeds, the optimiser and its budget, and a protocol.
// The `paper` protocol enforces how the paper's tables may be fitted: only on
// rows run without compensation (control.mode none), robot, servo, sensor and
// loop knobs shared by every experiment, hand knobs within documented human
// ranges, no controller setting ever fitted. The fit is written as a file the
// scenarios read (`calibration: {file, experiment}`; see scenarios/README.md).
#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace vfsim {

struct CalibrationKnob {
  std::string key;  // a scenario key, dotted
  double lo = 0, hi = 1, start = 0;
  bool shared = true;  // one value for every experiment, or one per experiment
  bool integer = false;  // rounded to a whole number before it is applied
};

// A value set from published data, not fitted, applied to every experiment
// and written into the fit's shared values with the rest.
struct CalibrationFixed {
  std::string key;
  double value = 0;
  std::string basis;  // where it comes from
};

struct CalibrationTarget {
  std::string experiment;  // the fit file's experiment name
  std::string scenario;    // the scenario file (resolved)
  std::string name;        // its variant, or "" for a single-scenario file
  std::string metric;      // mean_pos_mm or mean_ori_deg
  double value = 0;        // what the mean over the seeds should be
  double weight = 1;
};

struct Calibration {
  std::string file;
  std::string protocol = "paper";    // paper | free
  std::string algorithm = "bobyqa";  // bobyqa | neldermead
  int max_evaluations = 60;
  double xtol = 1e-3;                // relative to each knob's range
  std::string output;                // where --write puts the fit (resolved); "" none
  std::vector<std::uint64_t> seeds{1, 2, 3};
  std::vector<CalibrationFixed> fixed;
  std::vector<CalibrationKnob> knobs;
  std::vector<CalibrationTarget> targets, checks;
};

// Reads and checks a calibration file: every key, type and bound, that every
// target's scenario loads with each knob at its bounds, and the protocol.
// Throws InputError.
Calibration LoadCalibration(const std::string& file);

// One fitted parameter: a knob, for one experiment or ("") for all.
struct FitParameter {
  int knob = 0;
  std::string experiment;
  std::string Label(const Calibration& c) const;
};
std::vector<FitParameter> Parameters(const Calibration& c);

struct TargetResult {
  CalibrationTarget target;
  double sim = 0;       // mean over the seeds
  double sim_std = 0;   // their standard deviation
  bool completed = true;
};

struct CalibrationResult {
  std::vector<FitParameter> parameters;
  std::vector<double> values;  // per parameter, as applied (integers rounded)
  double objective = 0;
  int evaluations = 0;
  std::string stop_reason;
  std::vector<TargetResult> targets, checks;
};

// Fits c with `jobs` threads per evaluation and writes into out_dir:
// fit.yaml (the values, the residuals of targets and checks, the command),
// evaluations.csv (every point, its objective and each target's value) and
// objective.png (the objective against the evaluation; skipped, with a
// RenderError after everything else is written, where OSMesa is missing).
// `write_output`: also write fit.yaml to c.output. Objective: the weighted
// sum of squared log ratios sim/target.
CalibrationResult RunCalibration(const Calibration& c, int jobs, const std::string& out_dir, bool write_output,
                                 const std::string& command, std::ostream& log, const std::atomic<bool>* stop);

}  // namespace vfsim
