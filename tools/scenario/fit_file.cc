// fit.yaml, written and read in one place.
#include "tools/scenario/fit_file.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "tools/scenario/file_kind.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/schema.h"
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

// The fit's fields, declared once: ReadFit reads through them (every key
// required, nothing else allowed) and `vfsim schema --kind fit` documents
// them. FitYaml writes the same keys (a test holds the two together).
constexpr double kAny = std::numeric_limits<double>::infinity();
void Text(Archive* a, const char* key, std::string* v, const char* doc) { RequiredText(a, key, v, doc); }
void Number(Archive* a, const char* key, double* v, const char* unit, const char* doc) {
  RequiredNumber(a, key, v, -kAny, kAny, unit, doc);
}

void DeclareRow(Archive* a, FitFile::Row* row) {
  Text(a, "experiment", &row->experiment, "the fit's experiment of the row");
  Text(a, "scenario", &row->scenario, "the scenario file's name");
  Text(a, "name", &row->name, "its variant");
  Text(a, "metric", &row->metric, "mean_pos_mm or mean_ori_deg");
  Number(a, "target", &row->target, "the metric's unit", "the paper's value (or the calibration file's)");
  Number(a, "sim", &row->sim, "the metric's unit", "the simulation's mean over the seeds at the fit");
  Number(a, "sim_std", &row->sim_std, "the metric's unit", "their standard deviation");
  Number(a, "ratio", &row->ratio, "", "sim / target");
  a->Bool("completed", &row->completed, "every seed's run completed");
  a->Required("completed", "true or false");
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

namespace {

ScenarioReader& ReaderOf(Archive* a) { return dynamic_cast<ReadArchive&>(*a).reader(); }

// `ctx`: the file read, for the value trees and the lists of scalars (null: documenting).
void DeclareFit(Archive* a, FitFile* fit, const OwnFileSource* ctx) {
  std::string kind = ToString(FileKind::kFit);
  a->Choice("kind", &kind, {kind}, "what the file is (required)");
  Text(a, "command", &fit->command, "the command that wrote it, e.g. vfsim calibrate scenarios/paper/calibration.yaml --write");
  Number(a, "objective", &fit->objective, "", "the weighted sum of squared log ratios at the fit");
  a->Integer("evaluations", &fit->evaluations, 0, 1L << 40, "", "the optimiser's evaluations");
  a->Required("evaluations", "a whole number");
  a->External("shared", "the values every experiment's scenarios read: a map of scenario keys (fixed and fitted)",
              R"({"type": ["object", "null"]})");
  a->Required("shared", "a map of scenario keys");
  a->External("experiments", "each experiment's own values over `shared`: experiment -> a map of scenario keys",
              R"({"type": ["object", "null"], "additionalProperties": {"type": ["object", "null"]}})");
  a->Required("experiments", "a map of experiments");
  if (ctx) {
    ScenarioReader& r = ReaderOf(a);
    fit->shared = ValueTree(r, ctx->root, "shared");
    fit->experiments = ValueTree(r, ctx->root, "experiments");
    for (auto it = fit->experiments.begin(); it != fit->experiments.end(); ++it)
      if (!it->second.IsMap() && !it->second.IsNull())
        throw InputError(Where(ctx->layer, it->second) + "experiments." + it->first.as<std::string>() +
                         ": expected a map (allowed: a map of scenario keys)");
  }
  ListOf(a, "parameters", "each fitted value against its range", &fit->parameters,
         [&](Archive* e, FitFile::Parameter* q, int) {
           Text(e, "key", &q->key, "the scenario key fitted");
           RequiredText(e, "experiment", &q->experiment, "its experiment; empty when shared by all");
           Number(e, "value", &q->value, "the key's unit", "the fitted value");
           Number(e, "min", &q->min, "the key's unit", "the knob's lower bound");
           Number(e, "max", &q->max, "the key's unit", "its upper bound");
           e->Choice("at_bound", &q->at_bound, {"no", "min", "max"}, "within 2 % of its range of a bound");
           e->Required("at_bound", "no, min, max");
           e->Number("moves_targets_by", &q->moves_targets_by, 0, 1e9, "",
                     "at a bound: the largest |ln| change of a target with the value a tenth of its range inward "
                     "(below 0.01 the rows do not identify it); absent where not probed");
         });
  ListOf(a, "residuals", "the targets at the fit", &fit->residuals, [&](Archive* e, FitFile::Row* row, int) { DeclareRow(e, row); });
  ListOf(a, "checks", "the cross-checks at the fit", &fit->checks, [&](Archive* e, FitFile::Row* row, int) { DeclareRow(e, row); });
  ListOf(a, "sensitivity", "each cell's response to each sensitivity value (absent: none measured)", &fit->sensitivity,
         [&](Archive* e, FitFile::Sensitivity* c, int) {
           Text(e, "key", &c->key, "the scenario key stepped");
           Text(e, "experiment", &c->experiment, "the cell's experiment");
           Text(e, "name", &c->name, "the cell's variant");
           Text(e, "metric", &c->metric, "the cell's metric");
           Number(e, "value", &c->value, "the key's unit", "the cell's own value of the key");
           Number(e, "minus", &c->minus, "the key's unit", "the value run below it");
           Number(e, "plus", &c->plus, "the key's unit", "the value run above it");
           Number(e, "cell_minus", &c->cell_minus, "the metric's unit", "the cell's mean there");
           Number(e, "cell_plus", &c->cell_plus, "the metric's unit", "and there");
           Number(e, "elasticity", &c->elasticity, "", "d ln(cell) / d ln(value)");
           Text(e, "how", &c->how, "central, from 0, or why not measured");
         });
  ListOf(a, "chosen", "the controller values chosen among candidates (absent: none)", &fit->chosen,
         [&](Archive* e, FitFile::Chosen* c, int i) {
           Text(e, "key", &c->key, "the scenario key");
           e->External("rows", "the variants that use it", R"({"type": "array", "items": {"type": "string"}})");
           e->Required("rows", "a list of variant names");
           Number(e, "value", &c->value, "the key's unit", "the value chosen");
           e->External("among", "the candidates", R"({"type": "array", "items": {"type": "number"}})");
           e->Required("among", "a list of numbers");
           Text(e, "basis", &c->basis, "how it was chosen");
           if (!ctx) return;
           const YAML::Node node = ctx->root["chosen"][static_cast<std::size_t>(i)];
           c->rows = Scalars<std::string>(ReaderOf(e), ctx->layer, node, "rows", "a list of variant names");
           c->among = Scalars<double>(ReaderOf(e), ctx->layer, node, "among", "a list of numbers");
         });
}

}  // namespace

FitFile ReadFit(const std::string& path) {
  return ReadThrough<FitFile>(path, "fit file", FileKind::kFit, DeclareFit);
}

FieldDoc FitSchema() {
  return DocumentOf<FitFile>([](Archive* a, FitFile* fit) { DeclareFit(a, fit, nullptr); });
}

}  // namespace vfsim
