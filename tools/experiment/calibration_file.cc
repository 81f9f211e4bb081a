// The calibration file, declared once: the same declaration reads it (through
// ReadArchive: types, bounds, unknown keys, file:line) and documents it
// (DocArchive: `vfsim schema --calibration`).
#include "tools/experiment/calibration_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

#include "tools/experiment/run_output.h"
#include "tools/scenario/file_kind.h"
#include "tools/scenario/paper_values.h"
#include "tools/scenario/scenario.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/scenario_schema.h"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

constexpr double kAny = std::numeric_limits<double>::infinity();

bool StartsWith(const std::string& s, const std::string& head) { return s.rfind(head, 0) == 0; }

// Where a key lies among the paper protocol's kinds of parameter.
enum class KnobKind { kRobot, kHand, kOther };
KnobKind KindOf(const std::string& key) {
  for (const char* head : {"servo.", "sensor.", "loop.", "robot."})
    if (StartsWith(key, head)) return KnobKind::kRobot;
  if (StartsWith(key, "hand.")) return KnobKind::kHand;
  return KnobKind::kOther;
}

// What reading needs beyond the archive (null when documenting): the file,
// which paths are relative to; its root, for the lists of any length the
// archive does not read (seeds, a chosen value's rows and candidates); the
// scenario format, whose fields the keys name; the paper's values, where a
// target's `paper:` key is looked up.
struct ReadContext {
  std::string file;
  YAML::Node root;
  FieldDoc scenario;
  std::vector<HumanRangeDoc> human;
  std::optional<PaperValues> paper;
  std::string paper_path;
};

// The scenario field `key` names, which must exist and, for `number`, be a
// number or a whole number.
const FieldDoc& FieldOf(Archive* a, const ReadContext& ctx, const std::string& key, bool number) {
  const FieldDoc* f = FieldAt(ctx.scenario, key);
  const bool ok = f && (!number || f->kind == FieldDoc::Kind::kNumber || f->kind == FieldDoc::Kind::kInteger);
  if (!ok)
    a->Fail("key", "'" + key + "' is not " + (number ? "a number of the scenario format" : "a field of the scenario format"),
            number ? "a dotted key of a scenario number, e.g. servo.bandwidth_hz (`vfsim schema --markdown`)"
                   : "a dotted scenario key (`vfsim schema --markdown`)");
  return *f;
}

// v within the scenario field's own bounds.
void WithinField(Archive* a, const FieldDoc& f, const char* at, double v, const std::string& key) {
  if (v >= f.lo && v <= f.hi) return;
  a->Fail(at, ShortestDecimal(v) + " is outside " + key + "'s bounds",
          ShortestDecimal(f.lo) + " .. " + ShortestDecimal(f.hi) + (f.unit.empty() ? "" : " " + f.unit));
}

void Required(Archive* a, const char* key, const std::string& v, const char* allowed) {
  if (a->reading() && v.empty()) a->Fail(key, "missing", allowed);
}

void DeclareTarget(Archive* a, CalibrationTarget* t, const ReadContext* ctx) {
  std::string scenario;
  a->Text("scenario", &scenario, "the scenario file, relative to the calibration file", "(required)");
  Required(a, "scenario", scenario, "a scenario file, relative to the calibration file");
  if (ctx) {
    t->scenario = PathBeside(ctx->file, scenario);
    std::error_code ec;
    if (!fs::is_regular_file(t->scenario, ec)) a->Fail("scenario", "no such file " + t->scenario, "a scenario file");
  }
  a->Text("name", &t->name, "its variant", "none: a file of one scenario");
  t->experiment = ctx ? fs::path(t->scenario).stem().string() : "";
  a->Text("experiment", &t->experiment, "the fit file's experiment the row belongs to", "the scenario file's stem");
  a->Choice("metric", &t->metric, {"mean_pos_mm", "mean_ori_deg"}, "the run's metric the row is");
  const bool has_value = a->Has("value"), has_paper = a->Has("paper");
  if (a->reading() && has_value == has_paper)
    a->Fail(has_value ? "paper" : "value", "give the target as value or as paper, one of them",
            "value: a number, or paper: a key of scenarios/paper/paper_values.yaml such as table1.none.pos_mm");
  a->Number("value", &t->value, 1e-9, 1e9, "the metric's unit", "what the mean over the seeds should be (or `paper`)");
  std::string key;
  a->Text("paper", &key, "the value as a key of the `paper_values` file, e.g. table1.none.pos_mm (or `value`)", "—");
  if (ctx && has_paper) {
    if (ctx->paper_path.empty())
      a->Fail("paper", "a paper key needs the file of the paper's values",
              "paper_values: FILE at the top of the calibration file, e.g. paper_values.yaml");
    const std::optional<double> v = ctx->paper->Value(key);
    if (!v) a->Fail("paper", "'" + key + "' is not a number in " + ctx->paper_path, "e.g. table1.none.pos_mm, table2.none.ori_deg");
    t->value = *v;
  }
  a->Number("weight", &t->weight, 0, 1e6, "", "its weight in the objective");
}

void DeclareKnob(Archive* a, const Calibration& c, CalibrationKnob* k, const ReadContext* ctx) {
  a->Text("key", &k->key, "the scenario number fitted", "(required)");
  Required(a, "key", k->key, "a scenario key, e.g. servo.bandwidth_hz");
  a->Number("min", &k->lo, -kAny, kAny, "the key's unit", "the lower bound of the search, within the key's own");
  a->Number("max", &k->hi, -kAny, kAny, "the key's unit", "the upper bound, above min");
  if (a->reading() && !(k->hi > k->lo)) a->Fail("max", "not above min", "max > min");
  k->start = (k->lo + k->hi) / 2;
  a->Number("start", &k->start, -kAny, kAny, "the key's unit", "where the search starts, within min .. max");
  if (a->reading() && !(k->start >= k->lo && k->start <= k->hi))
    a->Fail("start", ShortestDecimal(k->start) + " is out of range", "within min .. max");
  a->Bool("shared", &k->shared, "one value for every experiment (true), or one per experiment");
  a->Bool("integer", &k->integer, "rounded to a whole number before it is applied");
  if (!ctx) return;
  const FieldDoc& field = FieldOf(a, *ctx, k->key, true);
  WithinField(a, field, "min", k->lo, k->key);
  WithinField(a, field, "max", k->hi, k->key);
  const KnobKind kind = KindOf(k->key);
  if (c.protocol == "paper") {
    if (kind == KnobKind::kOther)
      a->Fail("key", "'" + k->key + "' is not a robot, sensor or hand parameter; under the paper protocol "
                     "controller settings and the experiments follow the paper's text",
              "servo.*, sensor.*, loop.*, robot.*, hand.* (or protocol: free)");
    if (kind == KnobKind::kRobot && !k->shared)
      a->Fail("shared", "a robot or sensor parameter must be shared by every experiment under the paper protocol", "true");
    if (kind == KnobKind::kHand) {
      const HumanRangeDoc* range = nullptr;
      for (const HumanRangeDoc& h : ctx->human)
        if (k->key == h.key) range = &h;
      if (!range) {
        std::string keys;
        for (const HumanRangeDoc& h : ctx->human) keys += (keys.empty() ? "" : ", ") + h.key;
        a->Fail("key", "'" + k->key + "' has no documented human range", keys);
      }
      if (k->lo < range->lo || k->hi > range->hi)
        a->Fail("min", "bounds " + ShortestDecimal(k->lo) + " .. " + ShortestDecimal(k->hi) + " leave the documented human range",
                "within " + ShortestDecimal(range->lo) + " .. " + ShortestDecimal(range->hi) + " (sim/README.md)");
    }
  }
  for (const CalibrationKnob& other : c.knobs)
    if (&other != k && other.key == k->key) a->Fail("key", "'" + k->key + "' is declared twice", "each key once");
  for (const CalibrationFixed& f : c.fixed)
    if (f.key == k->key) a->Fail("key", "'" + k->key + "' is fixed and fitted both", "each key once");
}

std::uint64_t ReadSeed(Archive* a, const YAML::Node& s) {
  std::uint64_t v = 0;
  bool ok = s.IsScalar() && !s.as<std::string>().empty() && s.as<std::string>()[0] != '-';
  try {
    if (ok) v = s.as<std::uint64_t>();
  } catch (const YAML::Exception&) {
    ok = false;
  }
  if (!ok || v > (1ull << 53))
    a->Fail("seeds", "not a whole number 0 .. 2^53: " + (s.IsScalar() ? s.as<std::string>() : std::string("a map or list")),
            "whole numbers 0 .. 2^53, e.g. [1, 2, 3]");
  return v;
}

void DeclareCalibration(Archive* a, Calibration* c, ReadContext* ctx) {
  std::string kind = ToString(FileKind::kCalibration);
  a->Choice("kind", &kind, {kind}, "what the file is (required)");
  a->Choice("protocol", &c->protocol, {"paper", "free"},
            "`paper`: the paper's tables fitted only as its protocol allows (the file's header); `free`: any knob");
  a->Choice("algorithm", &c->algorithm, {"bobyqa", "neldermead"}, "NLopt's derivative-free optimiser");
  a->Child("budget", "", [&](Archive* b) {
    long evaluations = c->max_evaluations;
    b->Integer("evaluations", &evaluations, 1, 100000, "", "the optimiser's budget of evaluations");
    c->max_evaluations = static_cast<int>(evaluations);
    b->Number("xtol", &c->xtol, 1e-8, 0.5, "fraction of each knob's range", "stop when a step is below this");
  });
  std::string output;
  a->Text("output", &output, "where `vfsim calibrate --write` puts the fit, relative to this file", "—");
  if (ctx && !output.empty()) c->output = PathBeside(ctx->file, output);
  a->External("seeds", "the seeds every point runs, 1 to 1000 whole numbers 0 .. 2^53 (default [1, 2, 3])",
              R"({"type": "array", "items": {"type": "integer", "minimum": 0}, "minItems": 1, "maxItems": 1000})");
  if (ctx && ctx->root["seeds"].IsDefined()) {
    const YAML::Node seeds = ctx->root["seeds"];
    if (!seeds.IsSequence() || seeds.size() == 0 || seeds.size() > 1000)
      a->Fail("seeds", "expected a list of 1 to 1000 seeds", "e.g. [1, 2, 3]");
    c->seeds.clear();
    for (const YAML::Node& s : seeds) c->seeds.push_back(ReadSeed(a, s));
  }
  ListOf(a, "reading", "how the scenarios' equations are read: an override applied to every run", &c->reading,
         [&](Archive* e, CalibrationReading* v, int) {
           e->Text("key", &v->key, "a scenario key, e.g. control.manual_coupling", "(required)");
           Required(e, "key", v->key, "a scenario key, e.g. control.manual_coupling");
           e->Text("value", &v->value, "its value as --set takes it, e.g. per_block", "(required)");
           Required(e, "value", v->value, "the key's value as --set takes it, e.g. per_block");
           e->Text("basis", &v->basis, "why the equation is read so", "(required)");
           Required(e, "basis", v->basis, "why the equation is read so");
           if (ctx && c->protocol == "paper" && !StartsWith(v->key, "fixture.") && !StartsWith(v->key, "control.manual_"))
             e->Fail("key", "'" + v->key + "': under the paper protocol a reading says how an equation is read, not a value",
                     "fixture.*, control.manual_*");
           if (ctx) FieldOf(e, *ctx, v->key, false);
         });
  ListOf(a, "fixed", "a scenario number set from published data, for every experiment", &c->fixed,
         [&](Archive* e, CalibrationFixed* v, int) {
           e->Text("key", &v->key, "a scenario number, e.g. loop.command_delay_steps", "(required)");
           Required(e, "key", v->key, "a scenario key, e.g. loop.command_delay_steps");
           e->Number("value", &v->value, -kAny, kAny, "the key's unit", "its value, within the key's own bounds");
           e->Text("basis", &v->basis, "where the value comes from (a published figure)", "(required)");
           Required(e, "basis", v->basis, "where the value comes from (a published figure)");
           if (!ctx) return;
           if (c->protocol == "paper" && KindOf(v->key) != KnobKind::kRobot)
             e->Fail("key", "'" + v->key + "': only robot, servo, sensor and loop values are fixed for every experiment",
                     "servo.*, sensor.*, loop.*, robot.*");
           WithinField(e, FieldOf(e, *ctx, v->key, true), "value", v->value, v->key);
         });
  ListOf(a, "knobs", "a scenario number fitted, shared or per experiment", &c->knobs,
         [&](Archive* e, CalibrationKnob* k, int) { DeclareKnob(e, *c, k, ctx); });
  ListOf(a, "chosen", "a controller value chosen among candidates by refitting each (not fitted)", &c->chosen,
         [&](Archive* e, ChosenValue* v, int i) {
           e->Text("key", &v->key, "a scenario number, e.g. control.c_V", "(required)");
           Required(e, "key", v->key, "a scenario key, e.g. control.c_V");
           e->Number("value", &v->value, -kAny, kAny, "the key's unit", "the value chosen, which its rows' scenarios use");
           e->Text("basis", &v->basis, "how it was chosen", "(required)");
           Required(e, "basis", v->basis, "how it was chosen");
           e->External("rows", "the variants that use it, e.g. [none, autonomous]",
                       R"({"type": "array", "items": {"type": "string"}, "minItems": 1})");
           e->External("among", "the candidates it was chosen among",
                       R"({"type": "array", "items": {"type": "number"}})");
           if (!ctx) return;
           const YAML::Node node = ctx->root["chosen"][static_cast<std::size_t>(i)];
           try {
             for (const YAML::Node& n : node["rows"]) v->rows.push_back(n.as<std::string>());
             for (const YAML::Node& n : node["among"]) v->among.push_back(n.as<double>());
           } catch (const YAML::Exception&) {
             e->Fail("among", "expected rows: a list of variant names and among: a list of numbers",
                     "e.g. rows: [none], among: [0, 0.05]");
           }
           if (v->rows.empty()) e->Fail("rows", "missing", "the variants that use the value, e.g. [none, autonomous]");
           WithinField(e, FieldOf(e, *ctx, v->key, true), "value", v->value, v->key);
         });
  ListOf(a, "sensitivity", "a value whose effect on every cell is measured after the fit", &c->sensitivity,
         [&](Archive* e, SensitivityKnob* k, int) {
           e->Text("key", &k->key, "a scenario number, e.g. servo.bandwidth_hz", "(required)");
           Required(e, "key", k->key, "a scenario key, e.g. servo.bandwidth_hz");
           e->Number("step", &k->step, 1e-4, 0.9, "a fraction of the cell's value", "the central difference's step");
           e->Number("step_abs", &k->step_abs, 0, 1e9, "the key's unit",
                     "> 0: a cell whose value is 0 is stepped one-sided to this; 0: not measured");
           e->Bool("integer", &k->integer, "a whole number: stepped by 1");
           if (!ctx) return;
           FieldOf(e, *ctx, k->key, true);
           for (const SensitivityKnob& other : c->sensitivity)
             if (&other != k && other.key == k->key) e->Fail("key", "'" + k->key + "' is listed twice", "each key once");
         });
  std::string paper_path;
  a->Text("paper_values", &paper_path, "the paper's values (kind: paper_values), where targets' `paper:` keys are looked up", "—");
  if (ctx && !paper_path.empty()) {
    ctx->paper_path = PathBeside(ctx->file, paper_path);
    std::error_code ec;
    if (!fs::is_regular_file(ctx->paper_path, ec))
      a->Fail("paper_values", "no such file " + ctx->paper_path, "a YAML file of the paper's values, relative to this file");
    ctx->paper = ReadPaperValues(ctx->paper_path);
  }
  if (ctx && c->knobs.empty() && c->sensitivity.empty())
    a->Fail("knobs", "none declared", "a list of {key, min, max, start, shared} (or a sensitivity block alone)");
  ListOf(a, "targets", "a row the fit is fitted on", &c->targets,
         [&](Archive* e, CalibrationTarget* t, int) { DeclareTarget(e, t, ctx); });
  ListOf(a, "checks", "a row evaluated at the fit, not fitted (a cross-check)", &c->checks,
         [&](Archive* e, CalibrationTarget* t, int) { DeclareTarget(e, t, ctx); });
  if (ctx && c->targets.empty())
    a->Fail("targets", "none declared", "a list of {scenario, name, metric, value or paper, weight}");
}

// Every target's scenario must load with every knob at its bounds and start
// (the scenario's own checks name the key and its allowed values), and,
// under the paper protocol, run without compensation; a chosen value is what
// its rows' scenarios use; every sensitivity value loads.
void CheckAgainstScenarios(const Calibration& c, const YAML::Node& root) {
  const std::string& file = c.file;
  const std::vector<FitParameter> params = Parameters(c);
  const auto where = [&](const char* list, std::size_t i) {
    const YAML::Node n = root[list][i];
    return file + ":" + std::to_string(n.Mark().line + 1) + ": " + list + "[" + std::to_string(i) + "]: ";
  };
  const auto check = [&](const std::vector<CalibrationTarget>& list, const char* name) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const CalibrationTarget& t = list[i];
      for (const double corner : {0.0, 1.0, -1.0}) {
        std::vector<double> x;
        for (const FitParameter& p : params) {
          const CalibrationKnob& k = c.knobs[static_cast<std::size_t>(p.knob)];
          x.push_back(corner < 0 ? k.start : k.lo + corner * (k.hi - k.lo));
        }
        Scenario s;
        try {
          s = LoadScenario(t.scenario, t.name, PointSets(c, params, x, t.experiment, c.seeds[0]));
        } catch (const InputError& e) {
          throw InputError(where(name, i) + "its scenario does not load with the knobs at " +
                           (corner < 0 ? std::string("their start") : corner == 0 ? "their minimum" : "their maximum") +
                           ": " + e.what());
        }
        if (c.protocol == "paper" && s.control.mode != CompensationMode::kNone && name == std::string("targets"))
          throw InputError(where(name, i) + t.scenario + " " + t.name + ": control.mode is " + ToString(s.control.mode) +
                           "; the paper protocol fits only on the rows without compensation (allowed: a variant with "
                           "control.mode none; predicted rows may be checks)");
      }
    }
  };
  check(c.targets, "targets");
  check(c.checks, "checks");
  std::vector<double> start;
  for (const FitParameter& p : params) start.push_back(c.knobs[static_cast<std::size_t>(p.knob)].start);
  for (std::size_t i = 0; i < c.chosen.size(); ++i) {
    const ChosenValue& v = c.chosen[i];
    for (const auto* list : {&c.targets, &c.checks})
      for (const CalibrationTarget& t : *list) {
        if (std::find(v.rows.begin(), v.rows.end(), t.name) == v.rows.end()) continue;
        const double used = ScenarioValue(t.scenario, t.name, PointSets(c, params, start, t.experiment, c.seeds[0]), v.key);
        if (used != v.value)
          throw InputError(where("chosen", i) + t.scenario + " " + t.name + " uses " + v.key + " = " + ShortestDecimal(used) +
                           ", not the chosen " + ShortestDecimal(v.value) + " (allowed: the value its scenarios use)");
      }
  }
  for (std::size_t k = 0; k < c.sensitivity.size(); ++k) {
    const SensitivityKnob& knob = c.sensitivity[k];
    for (const auto* list : {&c.targets, &c.checks})
      for (const CalibrationTarget& t : *list) {
        const std::vector<std::string> sets = PointSets(c, params, start, t.experiment, c.seeds[0]);
        try {
          const double v = ScenarioValue(t.scenario, t.name, sets, knob.key);
          std::vector<double> values;  // pushed one by one: GCC 12 -O3 warns (nonnull) on a list assigned here
          if (knob.integer) {
            values.push_back(v - 1);
            values.push_back(v + 1);
          } else if (v != 0) {
            values.push_back(v * (1 - knob.step));
            values.push_back(v * (1 + knob.step));
          } else if (knob.step_abs > 0) {
            values.push_back(knob.step_abs);
          }
          for (const double w : values) {
            if (knob.integer && w < 0) continue;
            std::vector<std::string> at = sets;
            at.push_back(knob.key + "=" + ShortestDecimal(w));
            LoadScenario(t.scenario, t.name, at);
          }
        } catch (const InputError& e) {
          throw InputError(where("sensitivity", k) + t.scenario + " " + t.name + ": " + e.what());
        }
      }
  }
}

}  // namespace

std::string FitParameter::Label(const Calibration& c) const {
  const std::string& key = c.knobs[static_cast<std::size_t>(knob)].key;
  return experiment.empty() ? key : key + "@" + experiment;
}

std::vector<FitParameter> Parameters(const Calibration& c) {
  std::vector<std::string> experiments;
  for (const CalibrationTarget& t : c.targets)
    if (std::find(experiments.begin(), experiments.end(), t.experiment) == experiments.end())
      experiments.push_back(t.experiment);
  std::vector<FitParameter> params;
  for (std::size_t k = 0; k < c.knobs.size(); ++k) {
    if (c.knobs[k].shared) {
      params.push_back({static_cast<int>(k), ""});
    } else {
      for (const std::string& e : experiments) params.push_back({static_cast<int>(k), e});
    }
  }
  return params;
}

double Applied(const CalibrationKnob& k, double v) { return k.integer ? std::round(v) : v; }

std::vector<std::string> PointSets(const Calibration& c, const std::vector<FitParameter>& params,
                                   const std::vector<double>& x, const std::string& experiment, std::uint64_t seed) {
  std::vector<std::string> sets;
  for (const CalibrationReading& g : c.reading) sets.push_back(g.key + "=" + g.value);
  for (const CalibrationFixed& f : c.fixed) sets.push_back(f.key + "=" + ShortestDecimal(f.value));
  for (std::size_t i = 0; i < params.size(); ++i) {
    const FitParameter& p = params[i];
    if (!p.experiment.empty() && p.experiment != experiment) continue;
    const CalibrationKnob& k = c.knobs[static_cast<std::size_t>(p.knob)];
    sets.push_back(k.key + "=" + ShortestDecimal(Applied(k, x[i])));
  }
  sets.push_back("seed=" + std::to_string(seed));
  return sets;
}

double ScenarioValue(const std::string& scenario, const std::string& name, const std::vector<std::string>& sets,
                     const std::string& key) {
  const Scenario s = LoadScenario(scenario, name, sets);
  YAML::Node n = s.resolved;
  std::stringstream parts(key);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!n.IsMap() || !n[part]) throw InputError(key + ": not a key of " + scenario + " (allowed: a number key of the scenario)");
    n.reset(n[part]);
  }
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(key + ": not a number in " + scenario + " (allowed: a number key of the scenario)");
  }
}

double TargetMetric(const RunMetrics& m, const std::string& metric) {
  return metric == "mean_pos_mm" ? m.mean_pos_mm() : m.mean_ori_deg();
}

FieldDoc CalibrationSchema() {
  return DocumentOf<Calibration>([](Archive* a, Calibration* c) { DeclareCalibration(a, c, nullptr); });
}

Calibration LoadCalibration(const std::string& file) {
  const YAML::Node root = ReadYamlFile(file, "calibration file");
  if (!root.IsMap()) throw InputError(file + ":1: (top level): expected a map (allowed: protocol, knobs, targets, ...)");
  RequireKind(root, file, FileKind::kCalibration);
  Calibration c;
  c.file = file;
  ReadContext ctx;
  ctx.file = file;
  ctx.root = root;
  ctx.scenario = ScenarioSchema();
  ctx.human = HumanRanges(ctx.scenario);
  ReadArchive a(ScenarioReader({Layer{root, file}}, "", YAML::Node(YAML::NodeType::Map)));
  DeclareCalibration(&a, &c, &ctx);
  a.Finish();
  CheckAgainstScenarios(c, root);
  return c;
}

}  // namespace vfsim
