// fit.yaml: what `vfsim calibrate` writes, scenarios read through
// `calibration: {file, experiment}`, and the report and the sensitivity map
// show. Its format is declared here once: one writer (FitYaml) and one reader
// (ReadFit), which refuses a file vfsim did not write with file:line and key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

namespace vfsim {

struct FitFile {
  // The comment it opens with: the calibration file's name and the seeds.
  std::string calibration;
  std::vector<std::uint64_t> seeds;

  std::string command;  // how it was made, e.g. "vfsim calibrate scenarios/paper/calibration.yaml --write"
  double objective = 0;
  long evaluations = 0;

  // The values scenarios read, as scenario keys: `shared` under every
  // experiment, `experiments[name]` (a map, possibly empty) over them. Built
  // with SetValue; read back with their file lines (a scenario's error about
  // a value the fit sets names where the fit sets it).
  YAML::Node shared = YAML::Node(YAML::NodeType::Map);
  YAML::Node experiments = YAML::Node(YAML::NodeType::Map);

  // Each fitted value against its range; at_bound "no", "min" or "max".
  // At a bound, moves_targets_by: the largest relative change of a target
  // (|ln| of the ratio) with the value a tenth of its range inward, the
  // others held; -1 where it was not probed.
  struct Parameter {
    std::string key, experiment;  // experiment "" when shared
    double value = 0, min = 0, max = 0;
    std::string at_bound = "no";
    double moves_targets_by = -1;
  };
  // A target (`residuals`) or check (`checks`): the paper's value and the
  // simulation's mean over the seeds.
  struct Row {
    std::string experiment, scenario, name, metric;  // scenario: the file's name
    double target = 0, sim = 0, sim_std = 0, ratio = 0;
    bool completed = true;
  };
  // A controller value chosen among candidates (not fitted).
  struct Chosen {
    std::string key;
    std::vector<std::string> rows;
    double value = 0;
    std::vector<double> among;
    std::string basis;
  };
  // One cell's response to one value (tools/experiment/sensitivity.h).
  struct Sensitivity {
    std::string key, experiment, name, metric;
    double value = 0, minus = 0, plus = 0, cell_minus = 0, cell_plus = 0, elasticity = 0;
    std::string how;
  };
  std::vector<Parameter> parameters;
  std::vector<Row> residuals, checks;
  std::vector<Chosen> chosen;            // absent from the file when empty
  std::vector<Sensitivity> sensitivity;  // absent from the file when empty
};

// Sets the dotted scenario key ("hand.grip.stiffness_N_per_m") in a value tree.
void SetValue(YAML::Node tree, const std::string& dotted, double value);

// The file's text.
std::string FitYaml(const FitFile& fit);
// Writes it atomically (path + ".part", then renamed); runtime_error naming
// the file if it cannot.
void WriteFit(const std::string& path, const FitFile& fit);
// Reads one back: InputError (file:line: key: what (allowed: ...)) for a
// file that is not a fit vfsim wrote: another kind, a key unknown or
// missing, a value of the wrong type.
FitFile ReadFit(const std::string& path);

// The file's fields, for the documentation (`vfsim schema --kind fit`): the
// declaration ReadFit reads through.
struct FieldDoc;
FieldDoc FitSchema();

}  // namespace vfsim
