// The ledger: reading its declaration, what it must cover, and its table.
#include "tools/paper/paper_ledger.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "controller/number_format.h"
#include "tools/experiment/calibration.h"
#include "tools/experiment/sensitivity.h"
#include "tools/paper/paper_runs.h"
#include "tools/scenario/file_kind.h"
#include "tools/scenario/fit_file.h"
#include "tools/scenario/scenario.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/scenario_schema.h"
#include "tools/scenario/schema.h"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

// A scenario file's leaves as ledger keys: base. and scenarios.<name>. dropped,
// a hand script's segments as hand.script.<kind>.<field>.
void AddLeaves(const YAML::Node& map, std::set<std::string>* keys) {
  for (const auto& [key, node] : LeafNodes(map)) {
    if (key == "kind") continue;
    std::string k = key;
    if (k.rfind("base.", 0) == 0) k = k.substr(5);
    if (k.rfind("scenarios.", 0) == 0) k = k.substr(k.find('.', 10) + 1);
    if (k == "hand.script" && node.IsSequence()) {
      for (const YAML::Node& segment : node)
        for (auto it = segment.begin(); it != segment.end(); ++it)
          for (auto f = it->second.begin(); f != it->second.end(); ++f)
            keys->insert("hand.script." + it->first.as<std::string>() + "." + f->first.as<std::string>());
      continue;
    }
    keys->insert(k);
  }
}

std::vector<std::string> PaperFiles() {
  std::vector<std::string> files;
  for (const PaperGroup& g : PaperMatrix())
    if (std::find(files.begin(), files.end(), g.file) == files.end()) files.push_back(g.file);
  return files;
}

std::string FitPath(const std::string& paper_dir) {
  return LoadCalibration(paper_dir + "/" + PaperReadings().front().calibration).output;
}

std::string Text(const YAML::Node& n) {
  if (!n.IsDefined()) return "";
  if (n.IsScalar()) {
    double v = 0;
    return YAML::convert<double>::decode(n, v) && n.Scalar().size() > 6 ? Significant(v, 4) : n.Scalar();
  }
  if (n.IsSequence() && n.size() <= 6) {
    std::string s = "[";
    for (std::size_t i = 0; i < n.size(); ++i) s += (i ? ", " : "") + Text(n[i]);
    return s + "]";
  }
  return "(a list)";
}

// A hand script's value in a scenario file: every segment of that kind's.
std::string ScriptValue(const YAML::Node& file, const std::string& key) {
  const std::string rest = key.substr(std::string("hand.script.").size());
  const std::string kind = rest.substr(0, rest.find('.')), field = rest.substr(rest.find('.') + 1);
  YAML::Node script = NodeAt(file, "base.hand.script");
  if (!script.IsDefined()) script = NodeAt(file, "hand.script");
  std::set<std::string> values;
  if (script.IsSequence())
    for (const YAML::Node& s : script)
      if (s[kind] && s[kind][field]) values.insert(Text(s[kind][field]));
  std::string out;
  for (const std::string& v : values) out += (out.empty() ? "" : ", ") + v;
  return out;
}

}  // namespace

Ledger ReadLedger(const std::string& path) {
  OwnFile file(path, "ledger", FileKind::kLedger);
  Ledger l;
  l.path = path;
  ScenarioReader& r = file.reader;  // OwnFile has taken `kind:`
  std::set<std::string> seen;
  for (ScenarioReader& e : r.List("values")) {
    // Every key read before any is required, so that a misspelled key is
    // named as unknown rather than reported as the one it misspells.
    LedgerEntry v;
    v.key = e.Text("key", "");
    const std::string cls = e.Choice("class", "", {"stated", "published", "ours", "chosen"});
    v.source = e.Text("source", "");
    v.predicted_cell_in_view = e.Bool("predicted_cell_in_view", false);
    e.Finish();
    if (v.key.empty()) e.Fail("key", "missing", "a dotted scenario key");
    if (!seen.insert(v.key).second) e.Fail("key", "'" + v.key + "' has an entry already", "one entry per value");
    if (cls.empty()) e.Fail("class", "missing", "stated, published, ours, chosen (fitted values come from the fit)");
    for (const auto& [c, name] : kLedgerClassNames)
      if (cls == name) v.cls = c;
    if (v.source.empty()) e.Fail("source", "missing", "the paper's sentence, the citation or the basis");
    if (v.predicted_cell_in_view && v.cls != LedgerClass::kChosen)
      e.Fail("predicted_cell_in_view", "true for a value that is not chosen", "false, or class: chosen");
    l.entries.push_back(v);
  }
  r.Finish();
  return l;
}

std::vector<std::string> LedgerKeysRequired(const std::string& paper_dir) {
  std::set<std::string> keys;
  for (const std::string& f : PaperFiles()) AddLeaves(ReadYamlFile(paper_dir + "/" + f, "scenario file"), &keys);
  const FitFile fit = ReadFit(FitPath(paper_dir));
  for (const auto& [key, node] : LeafNodes(fit.shared)) keys.insert(key);
  for (auto it = fit.experiments.begin(); it != fit.experiments.end(); ++it)
    for (const auto& [key, node] : LeafNodes(it->second)) keys.insert(key);
  const std::string sensitivity = paper_dir + "/sensitivity.fit.yaml";
  if (fs::exists(sensitivity))
    for (const SensitivityCell& c : SensitivityOf(ReadFit(sensitivity))) keys.insert(c.key);
  return {keys.begin(), keys.end()};
}

std::vector<std::string> MissingFromLedger(const std::string& paper_dir, const Ledger& ledger) {
  std::set<std::string> have;
  for (const LedgerEntry& e : ledger.entries) have.insert(e.key);
  const FitFile fit = ReadFit(FitPath(paper_dir));
  for (const FitFile::Parameter& p : fit.parameters) have.insert(p.key);
  for (const FitFile::Chosen& c : fit.chosen) have.insert(c.key);
  std::vector<std::string> missing;
  for (const std::string& k : LedgerKeysRequired(paper_dir))
    if (!have.count(k)) missing.push_back(k);
  return missing;
}

void WriteLedger(std::ostream& md, const std::string& paper_dir) {
  const Ledger ledger = ReadLedger(paper_dir + "/ledger.yaml");
  const FitFile fit = ReadFit(FitPath(paper_dir));
  const FieldDoc schema = ScenarioSchema();
  std::vector<SensitivityCell> cells;
  if (fs::exists(paper_dir + "/sensitivity.fit.yaml")) cells = SensitivityOf(ReadFit(paper_dir + "/sensitivity.fit.yaml"));
  // Each experiment's None row, resolved, and its file as written.
  struct Experiment {
    const char *name, *file;
    YAML::Node resolved, written;
  };
  std::vector<Experiment> experiments = {{"translational", "translational.yaml", {}, {}},
                                         {"pivot", "pivot.yaml", {}, {}}};
  for (Experiment& e : experiments) {
    e.resolved = LoadScenario(paper_dir + "/" + e.file, "none", {}, {}).resolved;
    e.written = ReadYamlFile(paper_dir + "/" + e.file, "scenario file");
  }
  const auto value = [&](const Experiment& e, const std::string& key) {
    return key.rfind("hand.script.", 0) == 0 ? ScriptValue(e.written, key) : Text(NodeAt(e.resolved, key));
  };
  const auto moves = [&](const std::string& key) {
    const SensitivityCell* most = nullptr;
    for (const SensitivityCell& c : cells)
      if (c.key == key && std::isfinite(c.elasticity) && (!most || std::abs(c.elasticity) > std::abs(most->elasticity)))
        most = &c;
    if (!most) return std::string("—");
    return most->cell.experiment + " " + most->cell.name + " " + (most->cell.metric == "mean_pos_mm" ? "pos" : "ori") +
           " " + (most->elasticity >= 0 ? "+" : "") + Fixed(most->elasticity, 2);
  };

  std::vector<LedgerEntry> rows = ledger.entries;
  std::set<std::string> fitted_keys;
  for (const FitFile::Parameter& p : fit.parameters)
    if (fitted_keys.insert(p.key).second)
      rows.push_back({p.key, LedgerClass::kFitted,
                      std::string("on the None rows, ") + (p.experiment.empty() ? "shared" : "per experiment") + ", " +
                          ShortestDecimal(p.min) + " .. " + ShortestDecimal(p.max) +
                          (p.at_bound == "no" ? "" : ", at its " + p.at_bound),
                      false});
  for (const FitFile::Chosen& c : fit.chosen) {
    std::string among, on;
    for (double a : c.among) among += (among.empty() ? "" : ", ") + ShortestDecimal(a);
    for (const std::string& r : c.rows) on += (on.empty() ? "" : ", ") + r;
    rows.push_back({c.key, LedgerClass::kChosen, "on the None rows, for " + on + ", among " + among + ": " + c.basis, false});
  }
  const std::vector<std::string> required = LedgerKeysRequired(paper_dir);
  std::stable_sort(rows.begin(), rows.end(), [](const LedgerEntry& a, const LedgerEntry& b) { return a.cls > b.cls; });

  int fitted = 0, chosen = 0, in_view = 0;
  for (const LedgerEntry& e : rows) {
    fitted += e.cls == LedgerClass::kFitted;
    chosen += e.cls == LedgerClass::kChosen;
    in_view += e.predicted_cell_in_view;
  }
  md << "## The ledger: every value the cells rest on\n\n"
     << "Every value the paper's scenario files, the fit and the sensitivity study set, with its class: *stated* in "
        "the paper (the sentence), *published* (the citation), *ours* (a stated basis, no published figure), "
        "*chosen* (on which rows), *fitted* on the None rows (from the fit itself). Declared once in "
        "`scenarios/paper/ledger.yaml`; `tests/paper` fails if a value has no entry. The last column is the cell the "
        "value moves most (`d ln(cell) / d ln(value)`, the sensitivity study below; — where it was not measured).\n\n"
     << "**Fitted and chosen: " << fitted + chosen << " (" << fitted << " fitted, " << chosen << " chosen), on the "
     << fit.residuals.size() << " None cells they are fitted on";
  if (in_view)
    md << "; " << in_view << " of the chosen ones were chosen with a predicted cell in view (⚠) and are not yet "
          "derived from a basis that names none";
  md << ".**\n\n| value | unit | class | translational | pivot | source | moves most |\n|---|---|---|---|---|---|---|\n";
  for (const LedgerEntry& e : rows) {
    if (e.cls != LedgerClass::kFitted && e.cls != LedgerClass::kChosen &&
        std::find(required.begin(), required.end(), e.key) == required.end())
      continue;  // an entry nothing names any more: the test says so
    const FieldDoc* f = e.key.rfind("hand.script.", 0) == 0 ? nullptr : FieldAt(schema, e.key);
    md << "| `" << e.key << "` | " << (f ? f->unit : std::string()) << " | " << NameIn(kLedgerClassNames, e.cls)
       << (e.predicted_cell_in_view ? " ⚠" : "") << " | " << value(experiments[0], e.key) << " | "
       << value(experiments[1], e.key) << " | " << e.source << " | " << moves(e.key) << " |\n";
  }
  md << "\n";
}

}  // namespace vfsim
