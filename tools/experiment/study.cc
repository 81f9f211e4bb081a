// Studies: the study file's declaration, the plan, running it, its table.
#include "tools/experiment/study.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include "tools/experiment/experiment.h"
#include "tools/experiment/parallel.h"
#include "tools/experiment/summary.h"
#include "tools/experiment/sweep_design.h"
#include "tools/scenario/build_info.h"
#include "tools/scenario/sha256.h"
#include "tools/scenario/scenario.h"
#include "tools/scenario/scenario_schema.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/render/plot.h"

namespace vfsim {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A name that is a folder: letters, digits, _ and -.
bool FolderName(const std::string& s) {
  return !s.empty() && s.size() <= 64 &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
}

// A list of scalars (any length) at node[key], each text.
std::vector<std::string> Texts(const Layer& layer, const YAML::Node& node, const std::string& where,
                               const char* allowed) {
  std::vector<std::string> out;
  if (!node.IsSequence() || node.size() == 0)
    throw InputError(Where(layer, node) + where + ": expected a list (allowed: " + allowed + ")");
  for (const YAML::Node& e : node) {
    if (!e.IsScalar()) throw InputError(Where(layer, e) + where + ": not text (allowed: " + allowed + ")");
    out.push_back(e.Scalar());
  }
  return out;
}

// Every number of summary.json, by dotted key: what a study may report.
void NumberLeaves(const FieldDoc& f, const std::string& at, std::vector<std::string>* out) {
  const std::string key = at.empty() ? f.key : at + "." + f.key;
  if (f.kind == FieldDoc::Kind::kNumber || f.kind == FieldDoc::Kind::kInteger) out->push_back(key);
  if (f.kind == FieldDoc::Kind::kMap)
    for (const FieldDoc& c : f.children) NumberLeaves(c, key, out);
}
std::vector<std::string> SummaryNumbers() {
  std::vector<std::string> out;
  for (const FieldDoc& c : SummarySchema().children) NumberLeaves(c, "", &out);
  return out;
}

// A map of scenario keys at `node` as --set assignments.
std::vector<std::string> Assignments(const Layer& layer, const YAML::Node& node, const std::string& key) {
  std::vector<std::string> sets;
  if (!node || node.IsNull()) return sets;
  if (!node.IsMap()) throw InputError(Where(layer, node) + key + ": expected a map (allowed: scenario keys and their values)");
  for (auto it = node.begin(); it != node.end(); ++it) {
    YAML::Emitter out;
    out << YAML::Flow << it->second;
    sets.push_back(it->first.Scalar() + "=" + out.c_str());
  }
  return sets;
}

void DeclareStudy(Archive* a, StudyFile* s, const OwnFileSource* ctx) {
  std::string kind = ToString(FileKind::kStudy);
  a->Choice("kind", &kind, {kind}, "what the file is (required)");
  a->Text("name", &s->name, "shown in outputs", "the file stem");
  ListOf(a, "tasks", "the tasks every participant does under every condition", &s->tasks,
         [&](Archive* e, StudyFile::Task* t, int) {
           RequiredText(e, "name", &t->name, "the task's name (a folder name: letters, digits, _ and -)");
           RequiredText(e, "scenario", &t->file, "its scenario file, relative to this file or absolute");
           e->Text("variant", &t->variant, "which scenario of a file that holds several", "the file's only one");
           e->External("set", "scenario keys and their values for every trial of the task (record.ticks: false ...)",
                       R"({"type": ["object", "null"]})");
         });
  a->Required("tasks", "a list of {name, scenario, variant}");
  ListOf(a, "conditions", "what is compared: each a set of scenario overrides", &s->conditions,
         [&](Archive* e, StudyFile::Condition* c, int) {
           RequiredText(e, "name", &c->name, "the condition's name (a folder name)");
           e->External("set", "scenario keys and their values (as --set key=value): a law, its gains, a fixture",
                       R"({"type": ["object", "null"]})");
         });
  a->Required("conditions", "a list of {name, set}");
  long trials = s->trials, practice = s->practice, seed = static_cast<long>(s->seed);
  a->Integer("trials", &trials, 1, 1000, "", "trials per participant, condition and task");
  a->Integer("practice", &practice, 0, 100, "", "practice trials per participant and condition, first (not analysed)");
  EnumField(a, "order", &s->order, kStudyOrderNames,
            "the conditions' order per participant: a balanced Latin square (Williams), random from the seed, or "
            "the file's");
  a->Integer("seed", &seed, 0, 1L << 53, "", "the random order, the simulated participants and every trial's seed");
  a->External("metrics", "summary.json's numbers to report, by dotted key (`vfsim schema --kind summary`)",
              R"({"type": "array", "items": {"type": "string"}})");
  a->Required("metrics", "a list of summary.json's numbers");
  a->Child("participants", "who takes part: pseudonymous ids, or simulated ones", [&](Archive* p) {
    long simulated = s->simulated;
    p->Integer("simulated", &simulated, 0, 10000, "",
               "simulated participants, each a scripted hand drawn from the documented human ranges");
    p->External("ids", "real participants' pseudonymous ids (folder names); nothing else identifies a person",
                R"({"type": "array", "items": {"type": "string"}})");
    s->simulated = static_cast<int>(simulated);
  });
  s->trials = static_cast<int>(trials);
  s->practice = static_cast<int>(practice);
  s->seed = static_cast<std::uint64_t>(seed);
  if (!ctx) return;
  // The values a declaration cannot give, read from the file itself.
  const Layer& layer = ctx->layer;
  const YAML::Node& root = ctx->root;
  s->path = layer.source;
  if (s->name.empty()) s->name = fs::path(layer.source).stem().string();
  std::set<std::string> seen;
  for (std::size_t i = 0; i < s->tasks.size(); ++i) {
    const YAML::Node n = root["tasks"][i];
    const std::string key = "tasks[" + std::to_string(i) + "]";
    if (!FolderName(s->tasks[i].name) || !seen.insert("task " + s->tasks[i].name).second)
      throw InputError(Where(layer, n["name"]) + key + ".name: '" + s->tasks[i].name +
                       "' (allowed: a new name of letters, digits, _ and -)");
    s->tasks[i].file = PathBeside(layer.source, s->tasks[i].file);
    s->tasks[i].sets = Assignments(layer, n["set"], key + ".set");
  }
  for (std::size_t i = 0; i < s->conditions.size(); ++i) {
    const YAML::Node n = root["conditions"][i];
    const std::string key = "conditions[" + std::to_string(i) + "]";
    StudyFile::Condition& c = s->conditions[i];
    if (!FolderName(c.name) || !seen.insert("condition " + c.name).second)
      throw InputError(Where(layer, n["name"]) + key + ".name: '" + c.name +
                       "' (allowed: a new name of letters, digits, _ and -)");
    const YAML::Node set = n["set"];
    c.sets = Assignments(layer, set, key + ".set");
    // Checked once, here: every task under this condition loads.
    for (const StudyFile::Task& t : s->tasks) {
      std::vector<std::string> sets = t.sets;
      sets.insert(sets.end(), c.sets.begin(), c.sets.end());
      try {
        (void)LoadScenario(t.file, t.variant, sets);
      } catch (const InputError& e) {
        throw InputError(Where(layer, set ? set : n) + key + ".set: task " + t.name + ": " + e.what());
      }
    }
  }
  if (s->conditions.empty())
    throw InputError(Where(layer, root) + "conditions: none (allowed: a list of {name, set})");
  if (s->tasks.empty()) throw InputError(Where(layer, root) + "tasks: none (allowed: a list of {name, scenario})");
  const std::vector<std::string> numbers = SummaryNumbers();
  s->metrics = Texts(layer, root["metrics"], "metrics", "summary.json's numbers by dotted key");
  for (std::size_t i = 0; i < s->metrics.size(); ++i)
    if (std::find(numbers.begin(), numbers.end(), s->metrics[i]) == numbers.end()) {
      std::string allowed;
      for (const std::string& k : numbers)
        if (k.rfind("metrics.", 0) == 0 || k.rfind("safety.", 0) == 0) allowed += (allowed.empty() ? "" : ", ") + k;
      throw InputError(Where(layer, root["metrics"][i]) + "metrics[" + std::to_string(i) + "]: '" + s->metrics[i] +
                       "' is not a number of summary.json (allowed: " + allowed + ")");
    }
  const YAML::Node p = root["participants"];
  if (p && p["ids"]) {
    s->ids = Texts(layer, p["ids"], "participants.ids", "pseudonymous ids");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < s->ids.size(); ++i)
      if (!FolderName(s->ids[i]) || !ids.insert(s->ids[i]).second)
        throw InputError(Where(layer, p["ids"][i]) + "participants.ids[" + std::to_string(i) + "]: '" + s->ids[i] +
                         "' (allowed: a new id of letters, digits, _ and -)");
  }
  if (s->ids.empty() == (s->simulated == 0))
    throw InputError(Where(layer, p ? p : root) +
                     "participants: give ids or simulated, one of them (allowed: {ids: [P01, ...]} or {simulated: N})");
}

std::uint64_t Fnv1a(const std::string& text, std::uint64_t seed) {
  std::uint64_t h = 1469598103934665603ull ^ seed;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h >> 11;  // 53 bits: a scenario seed
}

json PlanJson(const StudyFile& study, const std::vector<StudyTrial>& plan) {
  json j;
  j["study"] = study.name;
  j["file"] = fs::path(study.path).filename().string();
  j["metrics"] = study.metrics;
  json tasks = json::array(), conditions = json::array(), trials = json::array();
  for (const StudyFile::Task& t : study.tasks) tasks.push_back({{"name", t.name}, {"variant", t.variant}, {"set", t.sets}});
  for (const StudyFile::Condition& c : study.conditions) conditions.push_back({{"name", c.name}, {"set", c.sets}});
  for (const StudyTrial& t : plan)
    trials.push_back({{"folder", t.folder}, {"participant", t.participant}, {"condition", t.condition},
                      {"task", t.task}, {"trial", t.trial}, {"practice", t.practice}, {"block", t.block},
                      {"position", t.position}, {"seed", t.seed}, {"sets", t.sets}});
  j["tasks"] = tasks;
  j["conditions"] = conditions;
  j["trials"] = trials;
  return j;
}

// A number at summary.json's dotted key (NaN if absent or null).
double At(const json& j, const std::string& dotted) {
  const json* n = &j;
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) {
    if (!n->is_object() || !n->contains(part)) return std::nan("");
    n = &(*n)[part];
  }
  return n->is_number() ? n->get<double>() : std::nan("");
}

}  // namespace

StudyFile ReadStudy(const std::string& path) {
  return ReadThrough<StudyFile>(path, "study file", FileKind::kStudy, DeclareStudy);
}

FieldDoc StudySchema() {
  return DocumentOf<StudyFile>([](Archive* a, StudyFile* s) { DeclareStudy(a, s, nullptr); });
}

std::vector<int> ConditionOrder(StudyOrder order, int n, int participant, std::uint64_t seed) {
  std::vector<int> out(n);
  for (int i = 0; i < n; ++i) out[i] = i;
  if (order == StudyOrder::kFixed || n == 1) return out;
  if (order == StudyOrder::kRandom) {
    std::mt19937_64 rng(Fnv1a("order/" + std::to_string(participant), seed));
    std::shuffle(out.begin(), out.end(), rng);
    return out;
  }
  // Williams: the first row 0, 1, n-1, 2, n-2, ...; row r adds r (mod n).
  // An odd n takes rows 0..n-1 and their mirrors.
  std::vector<int> first;
  for (int k = 0, lo = 1, hi = n - 1; k < n; ++k) first.push_back(k == 0 ? 0 : (k % 2 ? lo++ : hi--));
  const int rows = n % 2 ? 2 * n : n, row = participant % rows;
  for (int i = 0; i < n; ++i) out[i] = (first[i] + row % n) % n;
  if (row >= n) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<std::string> SimulatedIds(int n) {
  std::vector<std::string> ids;
  const int width = n >= 100 ? 3 : 2;
  for (int i = 1; i <= n; ++i) {
    std::string d = std::to_string(i);
    ids.push_back("S" + std::string(width - std::min<int>(width, d.size()), '0') + d);
  }
  return ids;
}

std::vector<std::vector<std::string>> SimulatedHands(int n, std::uint64_t seed) {
  Design d;
  d.samples = n;
  d.kind = "lhs";
  d.seed = seed;
  for (const HumanRangeDoc& h : HumanRanges(ScenarioSchema())) d.bounds.push_back({h.key, h.lo, h.hi});
  const std::vector<std::vector<std::string>> values = SampleDesign(d);
  std::vector<std::vector<std::string>> hands(n);
  for (int p = 0; p < n; ++p)
    for (std::size_t k = 0; k < d.bounds.size(); ++k) hands[p].push_back(d.bounds[k].key + "=" + values[p][k]);
  return hands;
}

std::vector<StudyTrial> PlanStudy(const StudyFile& study) {
  const bool simulated = study.ids.empty();
  const std::vector<std::string> ids = simulated ? SimulatedIds(study.simulated) : study.ids;
  const std::vector<std::vector<std::string>> hands =
      simulated ? SimulatedHands(study.simulated, study.seed) : std::vector<std::vector<std::string>>(ids.size());
  std::vector<StudyTrial> plan;
  for (std::size_t p = 0; p < ids.size(); ++p) {
    const std::vector<int> order =
        ConditionOrder(study.order, static_cast<int>(study.conditions.size()), static_cast<int>(p), study.seed);
    int position = 0;
    for (std::size_t b = 0; b < order.size(); ++b) {
      const StudyFile::Condition& c = study.conditions[order[b]];
      const auto add = [&](const StudyFile::Task& task, int trial, bool practice) {
        StudyTrial t;
        t.participant = ids[p];
        t.condition = c.name;
        t.task = task.name;
        t.trial = practice ? -trial : trial;
        t.practice = practice;
        t.block = static_cast<int>(b) + 1;
        t.position = ++position;
        t.folder = t.participant + "/" + c.name + "/" + task.name + (practice ? "_practice" : "_") + std::to_string(trial);
        t.seed = Fnv1a(t.folder, study.seed);
        t.sets = hands[p];
        t.sets.insert(t.sets.end(), task.sets.begin(), task.sets.end());
        t.sets.insert(t.sets.end(), c.sets.begin(), c.sets.end());
        t.sets.push_back("seed=" + std::to_string(t.seed));
        plan.push_back(t);
      };
      for (int k = 1; k <= study.practice; ++k)
        for (const StudyFile::Task& task : study.tasks) add(task, k, true);
      for (int k = 1; k <= study.trials; ++k)
        for (const StudyFile::Task& task : study.tasks) add(task, k, false);
    }
  }
  return plan;
}

std::vector<StudyTrial> PrepareStudy(const StudyFile& study, const std::string& dir) {
  const std::vector<StudyTrial> plan = PlanStudy(study);
  const json manifest = PlanJson(study, plan);
  fs::create_directories(dir);
  const fs::path manifest_path = fs::path(dir) / "study.json";
  if (fs::exists(manifest_path)) {
    std::ifstream in(manifest_path);
    json old;
    try {
      old = json::parse(in);
    } catch (const json::exception&) {
    }
    if (old != manifest)
      throw InputError(dir + ": holds another study's plan (study.json) (allowed: the same study file and values "
                       "to resume it, or a new folder)");
  } else {
    std::ofstream(manifest_path) << manifest.dump(1) << "\n";
  }
  return plan;
}

bool TrialDone(const std::string& folder, const std::string& resolved, bool redo_faulted, bool* faulted) {
  const fs::path f(folder);
  *faulted = false;
  if (!fs::exists(f / "summary.json") || !fs::exists(f / "scenario.yaml")) return false;
  if (!resolved.empty()) {
    std::ifstream in(f / "scenario.yaml");
    std::stringstream text;
    text << in.rdbuf();
    if (text.str() != resolved) return false;
  }
  const SummaryDigest d = ReadSummary((f / "summary.json").string());
  if (d.git_commit != GitCommit()) return false;
  *faulted = d.status == RunStatus::kFault;
  return d.status == RunStatus::kCompleted || (*faulted && !redo_faulted);
}

StudyRunReport RunStudy(const StudyFile& study, const StudyRunOptions& o, const std::string& dir) {
  if (!study.ids.empty())
    throw InputError(study.path + ": participants.ids: real participants' trials run in `vfsim live`: "
                     "`vfsim study run` does that (allowed here: participants: {simulated: N})");
  const std::vector<StudyTrial> plan = PrepareStudy(study, dir);
  StudyRunReport report;
  report.total = static_cast<int>(plan.size());
  std::map<std::string, const StudyFile::Task*> tasks;
  for (const StudyFile::Task& t : study.tasks) tasks[t.name] = &t;
  std::mutex mutex;
  const auto wall = std::chrono::steady_clock::now();
  int done = 0;
  ParallelFor(plan.size(), o.jobs, o.stop, [&](std::size_t i) {
    const StudyTrial& t = plan[i];
    const StudyFile::Task& task = *tasks.at(t.task);
    const Scenario s = LoadScenario(task.file, task.variant, t.sets);
    const fs::path folder = fs::path(dir) / t.folder;
    bool faulted = false;
    if (TrialDone(folder.string(), ResolvedScenarioText(s), o.redo_faulted, &faulted)) {
      std::lock_guard<std::mutex> lock(mutex);
      ++report.kept;
      report.faulted += faulted;
      ++done;
      return;
    }
    fs::remove_all(folder);  // a trial in progress when the study stopped, or one to redo
    fs::create_directories(folder.parent_path());
    const auto t0 = std::chrono::steady_clock::now();
    const RunOutcome out = RunScenario(s, *LoadRobot(s), folder.string(), o.stop);
    std::lock_guard<std::mutex> lock(mutex);
    if (out.result.status == RunStatus::kInterrupted) {
      fs::remove_all(folder);  // lost: the one trial in progress
      report.interrupted = true;
      return;
    }
    ++report.ran;
    ++done;
    report.faulted += out.result.status == RunStatus::kFault;
    if (o.progress)
      std::fprintf(stderr, "vfsim: study [%d/%d] %s: %s (%.2f s)\n", done, report.total, t.folder.c_str(),
                   ToString(out.result.status),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
  if (o.stop && o.stop->load()) report.interrupted = true;
  std::ofstream(fs::path(dir) / "trials.csv") << StudyTable(dir);
  if (o.progress)
    std::fprintf(stderr, "vfsim: study %s: %d trials, %d run, %d kept from before, %d faulted%s, %.0f s\n",
                 study.name.c_str(), report.total, report.ran, report.kept, report.faulted,
                 report.interrupted ? ", interrupted (run the same command to resume)" : "",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count());
  return report;
}

std::string StudyTable(const std::string& dir) {
  const fs::path manifest_path = fs::path(dir) / "study.json";
  std::ifstream in(manifest_path);
  if (!in) throw InputError(dir + ": no study.json (allowed: a folder `vfsim study run` wrote)");
  json plan;
  try {
    plan = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(manifest_path.string() + ": not a study plan: " + e.what());
  }
  const std::vector<std::string> metrics = plan.at("metrics").get<std::vector<std::string>>();
  std::ostringstream out;
  out << "participant,condition,task,trial,block,position,practice,status";
  for (const std::string& m : metrics) out << "," << m;
  out << "\n";
  for (const json& t : plan.at("trials")) {
    const fs::path summary = fs::path(dir) / t.at("folder").get<std::string>() / "summary.json";
    if (!fs::exists(summary)) continue;
    std::ifstream s(summary);
    const json j = json::parse(s);
    out << t.at("participant").get<std::string>() << "," << t.at("condition").get<std::string>() << ","
        << t.at("task").get<std::string>() << "," << t.at("trial").get<int>() << "," << t.at("block").get<int>() << ","
        << t.at("position").get<int>() << "," << (t.at("practice").get<bool>() ? 1 : 0) << ","
        << j.value("status", std::string("?"));
    for (const std::string& m : metrics) {
      const double v = At(j, m);
      out << ",";
      if (std::isfinite(v)) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.10g", v);
        out << buf;
      }
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace vfsim

namespace vfsim {
namespace {

std::string AnalysisScript() {
  if (const char* env = std::getenv("VFSIM_STUDY_ANALYZE")) return env;
  return SourceDir() + "/tools/study_analyze.py";
}

// What made an analysis: this build's commit and the script's SHA-256.
std::string MadeBy(const std::string& script) {
  return "Made by vfsim commit " + std::string(GitCommit()) + ", the analysis " + fs::path(script).filename().string() +
         " sha256 " + Sha256File(script) + ".\n";
}

int RunAnalysis(const std::string& dir, double alpha, bool quiet) {
  const std::string script = AnalysisScript();
  if (!fs::exists(script)) throw InputError(script + ": the study analysis is missing (allowed: a source tree's tools/)");
  char a[32];
  std::snprintf(a, sizeof a, "%.6g", alpha);
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + dir + "' --alpha " + a + (quiet ? " > /dev/null" : "");
  const int status = std::system(cmd.c_str());
  if (status == 0) std::ofstream(fs::path(dir) / "analysis.md", std::ios::app) << "\n" << MadeBy(script);
  return status;
}

json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read");
  return json::parse(in);
}

// Two panels: each participant's mean per condition (a line each), and the
// conditions' means joined, each with its 95 % interval as a vertical bar.
void PlotMetric(OffscreenRenderer* r, const std::string& png, const std::string& title, const std::string& ylabel,
                const std::vector<std::string>& conditions, const std::vector<Series>& people, const Series& means) {
  std::string names;
  for (const std::string& c : conditions) names += (names.empty() ? "" : ", ") + c;
  Panel each{"each participant's mean, per condition", "", ylabel, people};
  each.legend = false;
  std::vector<Series> bars{means};
  bars[0].lo.clear(), bars[0].hi.clear();
  for (std::size_t i = 0; i < means.x.size(); ++i) {
    Series bar;
    bar.name = "95 % interval";
    std::copy(means.rgb, means.rgb + 3, bar.rgb);
    bar.x = {means.x[i], means.x[i]};
    bar.y = {means.lo[i], means.hi[i]};
    bars.push_back(bar);
  }
  Panel mean{"the conditions' means, each with its 95 % interval", "condition (1 .. " +
                 std::to_string(conditions.size()) + ": " + names + ")", ylabel, bars};
  mean.legend = false;
  WritePng(png, r->width(), r->height(), DrawPlot(r, title, {each, mean}));
}

}  // namespace

int AnalyzeStudy(const std::string& dir, double alpha, bool plots) {
  const std::string table = StudyTable(dir);
  std::ofstream(fs::path(dir) / "trials.csv") << table;
  const int status = RunAnalysis(dir, alpha, false);
  if (status != 0 || !plots) return status;
  const json analysis = ReadJson(fs::path(dir) / "analysis.json");
  // The table's rows, split once: the completed trials that are not practice
  // (the columns StudyTable writes first: participant, condition, task, trial,
  // block, position, practice, status, then the metrics).
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header;
  {
    std::stringstream in(table);
    bool first = true;
    for (std::string line; std::getline(in, line); first = false) {
      std::vector<std::string> f;
      std::stringstream l(line);
      for (std::string v; std::getline(l, v, ',');) f.push_back(v);
      if (first) header = std::move(f);
      else if (f.size() >= 8 && f[6] == "0" && f[7] == "completed") rows.push_back(std::move(f));
    }
  }
  const RobotModel model(ModelsDir() + "/pa10.xml");
  OffscreenRenderer r(model.m(), 1200, 860, RenderLook{false, false, 0, 150});
  for (const json& task : analysis.at("tasks")) {
    for (const json& m : task.at("metrics")) {
      const std::string metric = m.at("metric");
      std::vector<std::string> conditions;
      Series means;
      means.name = "mean";
      means.rgb[0] = 0.1f, means.rgb[1] = 0.3f, means.rgb[2] = 0.7f;
      for (const json& c : m.at("conditions")) {
        conditions.push_back(c.at("condition"));
        if (c.at("mean").is_null()) continue;
        means.x.push_back(static_cast<double>(conditions.size()));
        means.y.push_back(c.at("mean").get<double>());
        means.lo.push_back(c.at("ci95")[0].is_null() ? means.y.back() : c.at("ci95")[0].get<double>());
        means.hi.push_back(c.at("ci95")[1].is_null() ? means.y.back() : c.at("ci95")[1].get<double>());
      }
      // The participants' means per condition, from the table.
      std::map<std::string, std::map<std::string, std::pair<double, int>>> sums;
      const auto col = static_cast<std::size_t>(std::find(header.begin(), header.end(), metric) - header.begin());
      for (const std::vector<std::string>& f : rows) {
        if (f.size() <= col || f[2] != task.at("task").get<std::string>() || f[col].empty()) continue;
        auto& s = sums[f[0]][f[1]];
        s.first += std::stod(f[col]);
        ++s.second;
      }
      std::vector<Series> people;
      int k = 0;
      for (const auto& [who, by] : sums) {
        Series s;
        s.name = who;
        const float* c = PlotColour(k++ % 8);
        std::copy(c, c + 3, s.rgb);
        for (std::size_t i = 0; i < conditions.size(); ++i)
          if (by.count(conditions[i])) {
            s.x.push_back(static_cast<double>(i + 1));
            s.y.push_back(by.at(conditions[i]).first / by.at(conditions[i]).second);
          }
        people.push_back(s);
      }
      const std::string png = (fs::path(dir) / ("study_" + task.at("task").get<std::string>() + "_" + metric + ".png")).string();
      PlotMetric(&r, png, "study: " + task.at("task").get<std::string>() + ", " + metric, metric, conditions,
                 people, means);
    }
  }
  return 0;
}

void StudyPower(const StudyFile& base, const std::vector<int>& sizes, int repeats, double alpha,
                const StudyRunOptions& options, const std::string& dir) {
  fs::create_directories(dir);
  // share[task/metric/pair][size] = repeats that found it.
  std::map<std::string, std::map<int, int>> found;
  std::map<std::string, std::map<int, int>> counted;
  for (const int n : sizes) {
    for (int rep = 0; rep < repeats; ++rep) {
      StudyFile s = base;
      s.ids.clear();
      s.simulated = n;
      s.seed = base.seed + 1000003ull * static_cast<std::uint64_t>(rep + 1) + static_cast<std::uint64_t>(n);
      const std::string sub =
          (fs::path(dir) / "repeats" / ("n" + std::to_string(n) + "_r" + std::to_string(rep + 1))).string();
      StudyRunOptions o = options;
      o.progress = false;
      const StudyRunReport rep_report = RunStudy(s, o, sub);
      if (rep_report.interrupted) throw InputError(dir + ": interrupted (run the same command to resume)");
      std::ofstream(fs::path(sub) / "trials.csv") << StudyTable(sub);
      if (RunAnalysis(sub, alpha, true) != 0) throw InputError(sub + ": the analysis failed");
      const json a = ReadJson(fs::path(sub) / "analysis.json");
      for (const json& task : a.at("tasks"))
        for (const json& m : task.at("metrics")) {
          if (!m.contains("pairs")) continue;
          for (const json& p : m.at("pairs")) {
            const std::string key = task.at("task").get<std::string>() + "," + m.at("metric").get<std::string>() + "," +
                                    p.at("a").get<std::string>() + "," + p.at("b").get<std::string>();
            found[key][n] += p.at("different").get<bool>();
            counted[key][n] += 1;
          }
        }
      if (options.progress)
        std::fprintf(stderr, "vfsim: power: %d participants, repeat %d of %d: %d trials (%d run)\n", n, rep + 1,
                     repeats, rep_report.total, rep_report.ran);
    }
  }
  std::ofstream csv(fs::path(dir) / "power.csv");
  csv << "task,metric,a,b,participants,repeats,found,power\n";
  std::ostringstream md;
  md << "# Power of the study `" << base.name << "`\n\n"
     << "Each number of participants: the simulated study run " << repeats
     << " times with fresh participants, each analysed; the power is the share of repeats in which the "
        "Holm-corrected paired test finds the pair different at alpha = "
     << alpha << ".\n\n"
     << "**A planning estimate, not a measurement.** The simulated participants vary as the hand model's "
        "documented human ranges say (`vfsim schema`: each range's basis), each drawn uniformly within it: "
        "not a measured population. A real study's people differ from each other and from trial to trial in "
        "ways the model does not have.\n\n"
     << "| task | metric | pair | ";
  for (const int n : sizes) md << n << " | ";
  md << "\n|---|---|---|";
  for (std::size_t i = 0; i < sizes.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& [key, by] : found) {
    std::vector<std::string> f;
    std::stringstream ss(key);
    for (std::string v; std::getline(ss, v, ',');) f.push_back(v);
    md << "| " << f[0] << " | " << f[1] << " | " << f[2] << " − " << f[3] << " | ";
    for (const int n : sizes) {
      const int c = counted[key][n], k = by.count(n) ? by.at(n) : 0;
      csv << key << "," << n << "," << c << "," << k << "," << (c ? double(k) / c : 0) << "\n";
      char b[16];
      std::snprintf(b, sizeof b, "%.2f", c ? double(k) / c : 0.0);
      md << b << " | ";
    }
    md << "\n";
  }
  md << "\n" << MadeBy(AnalysisScript());
  std::ofstream(fs::path(dir) / "power.md") << md.str();
  // The curve per task and metric: one line per pair.
  const RobotModel model(ModelsDir() + "/pa10.xml");
  OffscreenRenderer r(model.m(), 1200, 700, RenderLook{false, false, 0, 150});
  std::map<std::string, std::vector<Series>> curves;
  int k = 0;
  for (const auto& [key, by] : found) {
    std::vector<std::string> f;
    std::stringstream ss(key);
    for (std::string v; std::getline(ss, v, ',');) f.push_back(v);
    Series s;
    s.name = f[2] + " vs " + f[3];
    const float* c = PlotColour(k % 8);
    std::copy(c, c + 3, s.rgb);
    s.style = PlotStyle(k++ % 3);
    for (const int n : sizes) {
      s.x.push_back(n);
      s.y.push_back(counted[key][n] ? double(by.count(n) ? by.at(n) : 0) / counted[key][n] : 0);
    }
    curves[f[0] + "," + f[1]].push_back(s);
  }
  for (const auto& [name, series] : curves) {
    const std::string task = name.substr(0, name.find(',')), metric = name.substr(name.find(',') + 1);
    Panel p{"share of repeats finding the difference (alpha " + std::to_string(alpha).substr(0, 4) +
                ", Holm); simulated people: a planning estimate",
            "participants", "power", series};
    p.from_zero = true;
    WritePng((fs::path(dir) / ("power_" + task + "_" + metric + ".png")).string(), r.width(), r.height(),
             DrawPlot(&r, "study power: " + task + ", " + metric, {p}));
  }
  std::fputs(md.str().c_str(), stdout);
}

}  // namespace vfsim
