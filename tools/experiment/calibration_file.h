// The calibration file of `vfsim calibrate` (YAML, checked like a scenario:
// file:line: key: what (allowed: ...)), declared once through the schema's
// archive (tools/scenario/archive.h), which reads it and documents it
// (`vfsim schema --calibration`, scenarios/README.md):
//   reading  how the scenarios' equations are read (overrides, every run);
//   fixed    scenario keys set from published data, for every experiment;
//   knobs    scenario keys with bounds and a start, each shared by all
//            experiments or fitted once per experiment;
//   targets  mean errors of named scenario variants, with weights;
//   checks   the same, evaluated at the fit but not fitted (cross-checks);
//   chosen, sensitivity, seeds, the optimiser and its budget, a protocol.
// The `paper` protocol enforces how the paper's tables may be fitted: only on
// rows run without compensation (control.mode none), robot, servo, sensor and
// loop knobs shared by every experiment, hand knobs within documented human
// ranges, no controller setting ever fitted. Every key a file names must be a
// number of the scenario format, and every value given for it within that
// field's own bounds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/scenario/schema.h"

namespace vfsim {

struct RunMetrics;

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
  std::string metric = "mean_pos_mm";  // or mean_ori_deg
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

// The calibration file's fields, for the documentation (`vfsim schema
// --calibration`): the same declaration LoadCalibration reads through.
FieldDoc CalibrationSchema();

// One point's --set assignments for one experiment: the readings, the fixed
// values, the parameters at x (integers rounded) and the seed.
std::vector<std::string> PointSets(const Calibration& c, const std::vector<FitParameter>& params,
                                   const std::vector<double>& x, const std::string& experiment, std::uint64_t seed);

// A knob's value as applied: rounded for an integer knob.
double Applied(const CalibrationKnob& k, double v);

// The cell's own value of a dotted key in its resolved scenario. InputError
// naming the key if it is not a number there.
double ScenarioValue(const std::string& scenario, const std::string& name, const std::vector<std::string>& sets,
                     const std::string& key);

// A target's metric of a run (mean_pos_mm or mean_ori_deg).
double TargetMetric(const RunMetrics& m, const std::string& metric);

}  // namespace vfsim
