// `vfsim calibrate`: fits declared scenario knobs to target errors with a
// derivative-free optimiser (NLopt: BOBYQA or Nelder-Mead), running the runs
// of each evaluation in parallel. A calibration file (YAML, checked like a
// scenario: file:line: key: what (allowed: ...)) declares
//   reading  how the scenarios' equations are read (overrides, every run);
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

// How the scenarios' equations are read for this fit: a scenario override
// applied to every run (key=value, an enum's name), e.g. our reading of
// Eq. 15 beside the paper's as written.
struct CalibrationReading {
  std::string key, value;
  std::string basis;  // why this reading
};

struct CalibrationTarget {
  std::string experiment;  // the fit file's experiment name
  std::string scenario;    // the scenario file (resolved)
  std::string name;        // its variant, or "" for a single-scenario file
  std::string metric;      // mean_pos_mm or mean_ori_deg
  double value = 0;        // what the mean over the seeds should be
  double weight = 1;
};

// A value whose effect on every cell the sensitivity measures: the cells'
// d ln(cell) / d ln(value) by central differences, each cell about its own
// scenario's value v (after the fit), at v (1 +- step) with the seeds held.
struct SensitivityKnob {
  std::string key;       // a scenario key, dotted
  double step = 0.1;     // relative
  double step_abs = 0;   // > 0: a cell whose value is 0 is measured one-sided, 0 -> step_abs
  bool integer = false;  // a whole number: v +- 1 (relative steps would round away)
};

// A controller value the paper does not give, chosen by comparing readings
// each refitted on the None rows (not fitted by the optimiser, which the paper
// protocol forbids for controller settings): recorded with what it was chosen
// among, and checked against the scenarios that use it.
struct ChosenValue {
  std::string key;                 // e.g. control.c_V
  std::vector<std::string> rows;   // the variants that use it, e.g. none, autonomous
  double value = 0;
  std::vector<double> among;
  std::string basis;
};

struct Calibration {
  std::string file;
  std::string protocol = "paper";    // paper | free
  std::string algorithm = "bobyqa";  // bobyqa | neldermead
  int max_evaluations = 60;
  double xtol = 1e-3;                // relative to each knob's range
  std::string output;                // where --write puts the fit (resolved); "" none
  std::vector<std::uint64_t> seeds{1, 2, 3};
  std::vector<CalibrationReading> reading;  // applied to every run, before the fixed values
  std::vector<CalibrationFixed> fixed;
  std::vector<CalibrationKnob> knobs;
  std::vector<CalibrationTarget> targets, checks;
  std::vector<SensitivityKnob> sensitivity;  // none: no sensitivity
  std::vector<ChosenValue> chosen;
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
