// fit.yaml, written and read in one place.
#include "tools/scenario/fit_file.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "tools/scenario/file_kind.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/text_file.h"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

YAML::Node Num(double v) { return YAML::Load(ShortestDecimal(v)); }

YAML::Node RowsNode(const std::vector<FitFile::Row>& list) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (const FitFile::Row& r : list) {
    YAML::Node n(YAML::NodeType::Map);
    n["experiment"] = r.experiment;
    n["scenario"] = r.scenario;
    n["name"] = r.name;
    n["metric"] = r.metric;
    n["target"] = Num(r.target);
    n["sim"] = Num(r.sim);
    n["sim_std"] = Num(r.sim_std);
    n["ratio"] = Num(r.ratio);
    n["completed"] = r.completed;
    seq.push_back(n);
  }
  return seq;
}

// Reading: every key required, nothing else allowed.


FitFile::Row ReadRow(ScenarioReader r) {
  FitFile::Row row;
  row.experiment = RequiredText(r, "experiment");
  row.scenario = RequiredText(r, "scenario");
  row.name = RequiredText(r, "name");
  row.metric = RequiredText(r, "metric");
  row.target = RequiredNumber(r, "target");
  row.sim = RequiredNumber(r, "sim");
  row.sim_std = RequiredNumber(r, "sim_std");
  row.ratio = RequiredNumber(r, "ratio");
  RequireKey(r, "completed", "true or false");
  row.completed = r.Bool("completed", true);
  r.Finish();
  return row;
}

// A list of scalars at node[key] (any length), each read as T.
template <typename T>
std::vector<T> Scalars(const ScenarioReader& r, const Layer& layer, const YAML::Node& node, const std::string& key,
                       const char* allowed) {
  const YAML::Node list = node[key];
  if (!list.IsSequence()) r.Fail(key, "expected a list", allowed);
  std::vector<T> out;
  for (const YAML::Node& e : list) {
    try {
      out.push_back(e.as<T>());
    } catch (const YAML::Exception&) {
      throw InputError(Where(layer, e) + r.prefix() + "." + key + ": not " + allowed);
    }
  }
  return out;
}

// Maps in block style, as the writer makes them (`{}` reads as flow): what
// is read writes back as it was.
void BlockMaps(YAML::Node n) {
  if (!n.IsMap()) return;
  n.SetStyle(YAML::EmitterStyle::Block);
  for (auto it = n.begin(); it != n.end(); ++it) BlockMaps(it->second);
}

// A map of values at key of the file: kept as read, lines and all.
YAML::Node ValueTree(const ScenarioReader& r, const YAML::Node& root, const std::string& key) {
  RequireKey(r, key, "a map of scenario keys");
  YAML::Node n = root[key];
  if (!n.IsMap() && !n.IsNull()) r.Fail(key, "expected a map", "a map of scenario keys");
  if (!n.IsMap()) return YAML::Node(YAML::NodeType::Map);
  BlockMaps(n);
  return n;
}

}  // namespace

void SetValue(YAML::Node tree, const std::string& dotted, double value) {
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  YAML::Node node = tree;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node[parts[i]]) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[parts[i]]);
  }
  node[parts.back()] = Num(value);
}

std::string FitYaml(const FitFile& fit) {
  YAML::Node parameters(YAML::NodeType::Sequence);
  for (const FitFile::Parameter& p : fit.parameters) {
    YAML::Node n(YAML::NodeType::Map);
    n["key"] = p.key;
    n["experiment"] = p.experiment;
    n["value"] = Num(p.value);
    n["min"] = Num(p.min);
    n["max"] = Num(p.max);
    n["at_bound"] = p.at_bound;
    if (p.at_bound != "no" && p.moves_targets_by >= 0) n["moves_targets_by"] = Num(p.moves_targets_by);
    parameters.push_back(n);
  }
  YAML::Node root(YAML::NodeType::Map);
  root["kind"] = ToString(FileKind::kFit);
  root["command"] = fit.command;
  root["objective"] = Num(fit.objective);
  root["evaluations"] = fit.evaluations;
  root["shared"] = fit.shared;
  root["experiments"] = fit.experiments;
  root["parameters"] = parameters;
  root["residuals"] = RowsNode(fit.residuals);
  root["checks"] = RowsNode(fit.checks);
  if (!fit.sensitivity.empty()) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const FitFile::Sensitivity& s : fit.sensitivity) {
      YAML::Node n(YAML::NodeType::Map);
      n["key"] = s.key;
      n["experiment"] = s.experiment;
      n["name"] = s.name;
      n["metric"] = s.metric;
      n["value"] = Num(s.value);
      n["minus"] = Num(s.minus);
      n["plus"] = Num(s.plus);
      n["cell_minus"] = Num(s.cell_minus);
      n["cell_plus"] = Num(s.cell_plus);
      n["elasticity"] = Num(s.elasticity);
      n["how"] = s.how;
      seq.push_back(n);
    }
    root["sensitivity"] = seq;
  }
  if (!fit.chosen.empty()) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const FitFile::Chosen& v : fit.chosen) {
      YAML::Node n(YAML::NodeType::Map);
      n["key"] = v.key;
      for (const std::string& row : v.rows) n["rows"].push_back(row);
      n["value"] = Num(v.value);
      for (double a : v.among) n["among"].push_back(Num(a));
      n["basis"] = v.basis;
      seq.push_back(n);
    }
    root["chosen"] = seq;
  }
  YAML::Emitter e;
  e << root;
  std::ostringstream out;
  out << "# Written by vfsim " VFSIM_VERSION " calibrate from " << fit.calibration
      << ". Scenarios read `shared` and their experiment's values through\n"
      << "# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds "
      << "[";
  for (std::size_t i = 0; i < fit.seeds.size(); ++i) out << (i ? ", " : "") << fit.seeds[i];
  out << "]).\n" << e.c_str() << "\n";
  return out.str();
}

void WriteFit(const std::string& path, const FitFile& fit) {
  const std::string tmp = path + ".part";
  WriteTextFile(tmp, FitYaml(fit));
  fs::rename(tmp, path);
}

FitFile ReadFit(const std::string& path) {
  OwnFile file(path, "fit file", FileKind::kFit);
  const YAML::Node& root = file.root;
  const Layer& layer = file.layer;
  ScenarioReader& r = file.reader;
  FitFile fit;
  fit.command = RequiredText(r, "command");
  fit.objective = RequiredNumber(r, "objective");
  RequireKey(r, "evaluations", "a whole number");
  fit.evaluations = r.Integer("evaluations", 0, 0, 1L << 40);
  r.Skip("shared");
  r.Skip("experiments");
  fit.shared = ValueTree(r, root, "shared");
  fit.experiments = ValueTree(r, root, "experiments");
  for (auto it = fit.experiments.begin(); it != fit.experiments.end(); ++it)
    if (!it->second.IsMap() && !it->second.IsNull())
      throw InputError(Where(layer, it->second) + "experiments." + it->first.as<std::string>() +
                       ": expected a map (allowed: a map of scenario keys)");
  for (ScenarioReader& p : r.List("parameters")) {
    FitFile::Parameter q;
    q.key = RequiredText(p, "key");
    q.experiment = RequiredText(p, "experiment");
    q.value = RequiredNumber(p, "value");
    q.min = RequiredNumber(p, "min");
    q.max = RequiredNumber(p, "max");
    RequireKey(p, "at_bound", "no, min, max");
    q.at_bound = p.Choice("at_bound", "no", {"no", "min", "max"});
    if (p.Has("moves_targets_by")) q.moves_targets_by = p.Number("moves_targets_by", 0, 0, 1e9, "");
    p.Finish();
    fit.parameters.push_back(q);
  }
  for (ScenarioReader& row : r.List("residuals")) fit.residuals.push_back(ReadRow(row));
  for (ScenarioReader& row : r.List("checks")) fit.checks.push_back(ReadRow(row));
  for (ScenarioReader& s : r.List("sensitivity")) {
    FitFile::Sensitivity c;
    c.key = RequiredText(s, "key");
    c.experiment = RequiredText(s, "experiment");
    c.name = RequiredText(s, "name");
    c.metric = RequiredText(s, "metric");
    c.value = RequiredNumber(s, "value");
    c.minus = RequiredNumber(s, "minus");
    c.plus = RequiredNumber(s, "plus");
    c.cell_minus = RequiredNumber(s, "cell_minus");
    c.cell_plus = RequiredNumber(s, "cell_plus");
    c.elasticity = RequiredNumber(s, "elasticity");
    c.how = RequiredText(s, "how");
    s.Finish();
    fit.sensitivity.push_back(c);
  }
  const YAML::Node chosen = root["chosen"];
  std::size_t i = 0;
  for (ScenarioReader& v : r.List("chosen")) {
    FitFile::Chosen c;
    c.key = RequiredText(v, "key");
    c.value = RequiredNumber(v, "value");
    c.basis = RequiredText(v, "basis");
    v.Skip("rows");
    v.Skip("among");
    c.rows = Scalars<std::string>(v, layer, chosen[i], "rows", "a list of variant names");
    c.among = Scalars<double>(v, layer, chosen[i], "among", "a list of numbers");
    v.Finish();
    fit.chosen.push_back(c);
    ++i;
  }
  r.Finish();
  return fit;
}

}  // namespace vfsim
