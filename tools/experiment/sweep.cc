// Sweeps: expanding the points, sharding, resuming, running, merging.
#include "tools/experiment/sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tools/scenario/build_info.h"
#include "tools/experiment/csv.h"
#include "tools/experiment/parallel.h"
#include "tools/experiment/stats.h"
#include "tools/scenario/text_file.h"

namespace vfsim {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// Range and design values: 12 significant digits, so that 0:0.1:0.9 gives
// 0.3, not 0.30000000000000004.
std::string RangeValue(double v) {
  if (std::abs(v) < 1e-12) v = 0;
  return Significant(v, 12);
}

bool ParseDouble(const std::string& text, double* v) {
  if (text.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*v);
}

constexpr std::size_t kMaxValues = 100000;

// "first:step:last" or "linspace(first,last,n)"; false if the text is neither.
bool ParseRange(const std::string& flag_text, const std::string& spec, std::vector<std::string>* values) {
  const std::string allowed = " (allowed: v1,v2,..., first:step:last with a step toward last, or linspace(first,last,n)"
                              " with n >= 2; at most 100000 values)";
  if (spec.rfind("linspace(", 0) == 0) {
    double a = 0, b = 0, n = 0;
    std::vector<std::string> parts;
    if (spec.back() == ')') {
      std::stringstream in(spec.substr(9, spec.size() - 10));
      for (std::string p; std::getline(in, p, ',');) parts.push_back(p);
    }
    if (parts.size() != 3 || !ParseDouble(parts[0], &a) || !ParseDouble(parts[1], &b) || !ParseDouble(parts[2], &n) ||
        n < 2 || n != std::floor(n) || n > kMaxValues)
      throw InputError("--vary " + flag_text + ": not a linspace" + allowed);
    for (int i = 0; i < n; ++i) values->push_back(RangeValue(i + 1 == n ? b : a + (b - a) * i / (n - 1)));
    return true;
  }
  if (std::count(spec.begin(), spec.end(), ':') != 2 || spec.find_first_of("[{,") != std::string::npos) return false;
  const std::size_t c1 = spec.find(':'), c2 = spec.find(':', c1 + 1);
  double a = 0, step = 0, b = 0;
  if (!ParseDouble(spec.substr(0, c1), &a) || !ParseDouble(spec.substr(c1 + 1, c2 - c1 - 1), &step) ||
      !ParseDouble(spec.substr(c2 + 1), &b))
    return false;  // not numbers: a value that happens to hold colons
  const double count = std::floor((b - a) / step + 1e-9) + 1;
  if (step == 0 || !(count >= 1) || count > kMaxValues)
    throw InputError("--vary " + flag_text + ": the range " + spec + " is empty or too long" + allowed);
  for (long i = 0; i < static_cast<long>(count); ++i) values->push_back(RangeValue(a + step * static_cast<double>(i)));
  return true;
}

bool IsSeed(const std::string& key) { return key == "seed"; }

// A uniform double in [0, 1) from the generator's top 53 bits: the same on
// every standard library (std::uniform_real_distribution is not).
double Unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

std::string Sanitised(std::string name) {  // folder names: letters, digits and = . _ -
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '=' || c == '.' || c == '_' || c == '-')) c = '_';
  return name;
}

}  // namespace

Vary ParseVary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--vary " + text + ": expected key=v1,v2,... (allowed: a scenario key and its values)");
  Vary v{text.substr(0, eq), {}};
  const std::string spec = text.substr(eq + 1);
  if (!ParseRange(text, spec, &v.values)) {
    // Two numbers with a colon look like a range missing its step.
    if (const auto colon = spec.find(':'); colon != std::string::npos && spec.find(':', colon + 1) == std::string::npos &&
                                           spec.find_first_of(",[{") == std::string::npos) {
      double a = 0, b = 0;
      if (ParseDouble(spec.substr(0, colon), &a) && ParseDouble(spec.substr(colon + 1), &b))
        throw InputError("--vary " + text + ": a range needs its step (allowed: first:step:last, e.g. " + v.key + "=" +
                         spec.substr(0, colon) + ":" + ShortestDecimal((b - a) / 10) + ":" + spec.substr(colon + 1) +
                         ", or linspace(first,last,n), or v1,v2,...)");
    }
    int depth = 0;
    std::string cur;
    for (char c : spec) {
      if (c == '[' || c == '{') ++depth;
      if (c == ']' || c == '}') --depth;
      if (c == ',' && depth == 0) {
        v.values.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    v.values.push_back(cur);
  }
  std::set<std::string> seen;
  for (const std::string& value : v.values) {
    if (value.empty()) throw InputError("--vary " + text + ": an empty value (allowed: v1,v2,...)");
    if (!seen.insert(value).second)
      throw InputError("--vary " + text + ": " + value + " twice (allowed: each value once)");
    if (IsSeed(v.key) && value.find_first_not_of("0123456789") != std::string::npos)
      throw InputError("--vary " + text + ": seed " + value + " (allowed: non-negative whole numbers)");
  }
  return v;
}

Bound ParseBound(const std::string& text) {
  const auto eq = text.find('='), colon = text.find(':', eq == std::string::npos ? 0 : eq);
  Bound b;
  if (eq == std::string::npos || eq == 0 || colon == std::string::npos ||
      !ParseDouble(text.substr(eq + 1, colon - eq - 1), &b.low) || !ParseDouble(text.substr(colon + 1), &b.high) ||
      !(b.low < b.high))
    throw InputError("--bounds " + text + ": expected key=low:high with low < high (allowed: a scenario number key)");
  b.key = text.substr(0, eq);
  if (IsSeed(b.key)) throw InputError("--bounds " + text + ": seeds are not sampled (allowed: --vary seed=... or --trials)");
  return b;
}

std::vector<std::vector<std::string>> SampleDesign(const Design& d) {
  std::mt19937_64 g(d.seed);
  const std::size_t n = static_cast<std::size_t>(d.samples), dims = d.bounds.size();
  std::vector<std::vector<double>> unit(n, std::vector<double>(dims));
  for (std::size_t k = 0; k < dims; ++k) {
    std::vector<std::size_t> strata(n);
    for (std::size_t i = 0; i < n; ++i) strata[i] = i;
    for (std::size_t i = n; i > 1; --i) std::swap(strata[i - 1], strata[g() % i]);  // Fisher-Yates
    for (std::size_t i = 0; i < n; ++i)
      unit[i][k] = d.kind == "lhs" ? (static_cast<double>(strata[i]) + Unit(g)) / static_cast<double>(n) : Unit(g);
  }
  std::vector<std::vector<std::string>> out(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < dims; ++k)
      out[i].push_back(RangeValue(d.bounds[k].low + (d.bounds[k].high - d.bounds[k].low) * unit[i][k]));
  return out;
}

std::vector<std::string> SweepColumns(const SweepSpec& spec) {
  std::vector<std::string> columns;
  for (const Vary& v : spec.varies)
    if (!IsSeed(v.key)) columns.push_back(v.key);
  for (const Bound& b : spec.design.bounds) columns.push_back(b.key);
  return columns;
}

std::vector<SweepPoint> ExpandSweep(const SweepSpec& spec, std::uint64_t base_seed) {
  std::set<std::string> keys;
  const Vary* seeds = nullptr;
  for (const Vary& v : spec.varies) {
    if (!keys.insert(v.key).second) throw InputError("--vary " + v.key + ": varied twice (allowed: each key once)");
    if (IsSeed(v.key)) seeds = &v;
  }
  for (const Bound& b : spec.design.bounds)
    if (!keys.insert(b.key).second)
      throw InputError("--bounds " + b.key + ": already varied (allowed: each key in one --vary or --bounds)");
  if (seeds && spec.trials != 1)
    throw InputError("--trials " + std::to_string(spec.trials) +
                     " with --vary seed=...: the varied seeds are the trials (allowed: one of them)");
  if ((spec.design.samples > 0) != !spec.design.bounds.empty())
    throw InputError("--sample and --bounds: a random design needs both (allowed: --sample N --bounds key=low:high ...)");
  if (spec.design.kind != "lhs" && spec.design.kind != "uniform")
    throw InputError("--design " + spec.design.kind + " (allowed: lhs, uniform)");

  std::vector<SweepPoint> points{SweepPoint{}};
  for (const Vary& v : spec.varies) {
    if (IsSeed(v.key)) continue;
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : points)
      for (const std::string& value : v.values) {
        SweepPoint q = p;
        q.overrides.push_back({"--vary", v.key + "=" + value});
        q.values.push_back(value);
        q.dir_name += (q.dir_name.empty() ? "" : "__") + v.key + "=" + value;
        next.push_back(q);
      }
    points = next;
  }
  if (spec.design.samples > 0) {
    const std::vector<std::vector<std::string>> samples = SampleDesign(spec.design);
    // A sample's folder is named by its number in the design (its values are
    // in sweep.csv and its scenario.yaml): a name of every sampled value
    // would pass the file system's 255 characters for a dozen keys.
    const int width = static_cast<int>(std::to_string(samples.size() - 1).size());
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : points)
      for (std::size_t i = 0; i < samples.size(); ++i) {
        SweepPoint q = p;
        for (std::size_t k = 0; k < samples[i].size(); ++k) {
          const std::string& key = spec.design.bounds[k].key;
          q.overrides.push_back({"--bounds", key + "=" + samples[i][k]});
          q.values.push_back(samples[i][k]);
        }
        std::string number = std::to_string(i);
        number.insert(0, static_cast<std::size_t>(width) - number.size(), '0');
        q.dir_name += (q.dir_name.empty() ? "" : "__") + std::string("sample=") + number;
        next.push_back(q);
      }
    points = next;
  }
  if (spec.derive)
    for (SweepPoint& p : points)
      for (Override& o : spec.derive(p)) p.overrides.push_back(std::move(o));
  std::vector<std::uint64_t> seed_list;
  if (seeds)
    for (const std::string& s : seeds->values) seed_list.push_back(std::stoull(s));
  else
    for (int t = 0; t < spec.trials; ++t) seed_list.push_back(base_seed + static_cast<std::uint64_t>(t));
  std::vector<SweepPoint> out;
  std::map<std::string, std::string> folders;  // folder name -> the point it names
  for (const SweepPoint& p : points)
    for (std::uint64_t seed : seed_list) {
      SweepPoint q = p;
      q.seed = seed;
      q.overrides.push_back({seeds ? "--vary" : "--trials", "seed=" + std::to_string(seed)});
      const std::string raw = q.dir_name + (q.dir_name.empty() ? "" : "__") + "seed=" + std::to_string(seed);
      q.dir_name = Sanitised(raw);
      if (q.dir_name.size() > 240)
        throw InputError("--vary: the folder name " + q.dir_name.substr(0, 60) + "... is " +
                         std::to_string(q.dir_name.size()) +
                         " characters long (allowed: up to 240; vary fewer keys at once, or sample them with --bounds)");
      // Values that differ only in characters a folder name cannot hold would share a folder.
      if (const auto [it, fresh] = folders.emplace(q.dir_name, raw); !fresh)
        throw InputError("--vary: " + it->second + " and " + raw + " would both be the folder " + q.dir_name +
                         " (allowed: values that differ in letters, digits or = . _ -)");
      out.push_back(q);
    }
  return out;
}

Shard ParseShard(const std::string& text) {
  Shard s;
  int used = 0;
  if (std::sscanf(text.c_str(), "%d/%d%n", &s.index, &s.count, &used) != 2 || used != static_cast<int>(text.size()) ||
      s.count < 1 || s.index < 0 || s.index >= s.count)
    throw InputError("--shard " + text + " (allowed: K/N with 0 <= K < N, e.g. 0/4 .. 3/4)");
  return s;
}


namespace {

// What identifies a sweep, shard aside: sweep.json.
ordered_json Manifest(const SweepSpec& spec, const std::vector<std::string>& columns,
                      const std::vector<SweepPoint>& points, const std::string& provenance) {
  ordered_json j;
  j["vfsim_version"] = VFSIM_VERSION;
  j["git_commit"] = GitCommit();
  j["provenance"] = provenance;
  j["scenario"] = spec.recorded_file.empty() ? spec.file : spec.recorded_file;
  j["name"] = spec.name;
  j["sets"] = spec.sets;
  ordered_json varies = ordered_json::array();
  for (const Vary& v : spec.varies) varies.push_back({{"key", v.key}, {"values", v.values}});
  j["vary"] = varies;
  if (spec.design.samples > 0) {
    ordered_json bounds = ordered_json::array();
    for (const Bound& b : spec.design.bounds) bounds.push_back({{"key", b.key}, {"low", b.low}, {"high", b.high}});
    j["design"] = {{"kind", spec.design.kind}, {"samples", spec.design.samples}, {"seed", spec.design.seed},
                   {"bounds", bounds}};
  } else {
    j["design"] = nullptr;
  }
  j["trials"] = spec.trials;
  j["columns"] = columns;
  ordered_json list = ordered_json::array();
  for (const SweepPoint& p : points) list.push_back({{"dir", p.dir_name}, {"values", p.values}, {"seed", p.seed}});
  j["points"] = list;
  j["shard"] = nullptr;
  return j;
}

void WriteJson(const fs::path& path, const ordered_json& j) { WriteTextFile(path.string(), j.dump(2) + "\n"); }

ordered_json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read");
  try {
    return ordered_json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(path.string() + ": not JSON: " + e.what());
  }
}

// The points of a sweep.json, in order, and its columns; InputError naming
// the file if it is not one vfsim wrote.
std::vector<SweepPoint> PointsOf(const ordered_json& manifest, const fs::path& path, std::vector<std::string>* columns) {
  std::vector<SweepPoint> points;
  try {
    *columns = manifest.at("columns").get<std::vector<std::string>>();
    for (const ordered_json& j : manifest.at("points")) {
      SweepPoint p;
      p.dir_name = j.at("dir").get<std::string>();
      p.values = j.at("values").get<std::vector<std::string>>();
      p.seed = j.at("seed").get<std::uint64_t>();
      points.push_back(p);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not a sweep.json vfsim wrote (" + e.what() + ")");
  }
  return points;
}

// The row of a point, from its folder's summary.json (not run if none).
SweepRow ReadRow(const fs::path& dir, const SweepPoint& p) {
  SweepRow r;
  r.point = p;
  const fs::path summary = dir / p.dir_name / "summary.json";
  if (!fs::exists(summary)) return r;
  r.ran = true;
  r.summary = ReadSummary(summary.string());
  return r;
}

void WriteCsv(const fs::path& path, const std::string& provenance, const std::vector<std::string>& columns,
              const std::vector<SweepRow>& rows) {
  std::ostringstream csv;
  csv << "# " << provenance << "\n";
  csv << "run";
  for (const std::string& c : columns) csv << "," << CsvField(c);
  csv << ",seed,status";
  for (const RunFlag& f : RunFlags()) csv << "," << f.key;
  csv << ",mean_pos_mm,max_pos_mm,mean_ori_deg,max_ori_deg,t_half_pos_s\n";
  for (const SweepRow& r : rows) {
    csv << r.point.dir_name;
    for (const std::string& v : r.point.values) csv << "," << CsvQuoted(v);
    const SummaryDigest& d = r.summary;
    csv << "," << r.point.seed;
    if (!r.ran) {
      csv << ",not_run" << std::string(RunFlags().size() + 5, ',') << "\n";
      continue;
    }
    csv << "," << ToString(d.status);
    for (long n : d.flags) csv << "," << n;
    for (double v : {d.mean_pos_mm, d.max_pos_mm, d.mean_ori_deg, d.max_ori_deg, d.t_half_pos_s})
      csv << "," << Significant(v);
    csv << "\n";
  }
  WriteTextFile(path.string(), csv.str());
}

// The sweep's provenance line: vfsim and the checksums its points share.
std::string ProvenanceLine(const std::vector<std::optional<Scenario>>& loaded) {
  std::set<std::string> models, tools;
  for (const auto& s : loaded) models.insert(s->provenance.model_sha256), tools.insert(s->provenance.tool_sha256);
  const Provenance& p = loaded.front()->provenance;
  const auto one = [](const std::set<std::string>& s) {
    return s.size() != 1 ? "varies (see summary.json)" : s.begin()->empty() ? "none (no tool)" : *s.begin();
  };
  return std::string("vfsim ") + VFSIM_VERSION + " commit " + GitCommit() + "; scenario sha256 " + p.scenario_sha256 +
         "; model sha256 " + one(models) + "; tool sha256 " + one(tools);
}

// Progress of a sweep on stderr (SweepOptions).
class Progress {
 public:
  Progress(std::size_t total, const SweepOptions& o)
      : total_(total), on_(o.progress), tty_(o.tty), every_s_(o.progress_every_s) {}
  void Done(const SweepRun& r) {
    if (!on_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (r.resumed) return;
    ++ran_;
    const double elapsed = Seconds();
    const std::string flags = FlagWords(FlagCounts(r.outcome.result));
    const std::string what = std::string(ToString(r.outcome.result.status)) + (flags.empty() ? "" : " (" + flags + ")");
    if (tty_) {
      std::fprintf(stderr, "\r[%zu/%zu] %s, ETA %s %-40s", done_, total_, what.c_str(), Eta(elapsed).c_str(),
                   r.point.dir_name.c_str());
    } else {
      std::fprintf(stderr, "vfsim: [%zu/%zu] %s: %s (%s s)\n", done_, total_, r.point.dir_name.c_str(), what.c_str(),
                   Fixed(r.outcome.result.wall_time_s, 2).c_str());
      if (elapsed - last_line_s_ >= every_s_ && done_ < total_) Periodic(elapsed);
    }
    std::fflush(stderr);
  }
  void Resumed(std::size_t kept) {
    if (on_ && kept) std::fprintf(stderr, "vfsim: resuming: %zu of %zu points completed already\n", kept, total_);
  }
  void Finish() {
    if (!on_) return;
    if (tty_) std::fprintf(stderr, "\n");
    else Periodic(Seconds());
  }

 private:
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  std::string Eta(double elapsed) const {
    if (!ran_) return "?";
    return Fixed(elapsed / static_cast<double>(ran_) * static_cast<double>(total_ - done_), 0) + " s";
  }
  void Periodic(double elapsed) {
    last_line_s_ = elapsed;
    std::fprintf(stderr, "vfsim: %zu/%zu done, %s s elapsed, ETA %s\n", done_, total_, Fixed(elapsed, 0).c_str(),
                 Eta(elapsed).c_str());
  }
  std::size_t total_, done_ = 0, ran_ = 0;
  bool on_, tty_;
  double every_s_, last_line_s_ = 0;
  std::mutex mutex_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

SweepResult RunSweep(const SweepSpec& spec, const SweepOptions& o, const std::string& out_dir) {
  // The base seed is the scenario's own, after the user's --set.
  const std::uint64_t seed = LoadScenario(spec.file, spec.name, spec.sets).seed;
  const std::vector<SweepPoint> all = ExpandSweep(spec, seed);
  if (o.shard.count > static_cast<int>(all.size()))
    throw InputError("--shard " + std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count) + ": only " +
                     std::to_string(all.size()) + " points (allowed: N up to the number of points)");
  std::vector<SweepPoint> points;  // this shard's
  for (std::size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(o.shard.count)) == o.shard.index) points.push_back(all[i]);
  // Load (and check) every point before anything is written; in parallel, as
  // each load parses the model and solves IK. The first bad point is reported.
  std::vector<std::optional<Scenario>> loaded(points.size());
  std::vector<std::string> errors(points.size());
  ParallelFor(points.size(), o.jobs, nullptr, [&](std::size_t i) {
    try {
      loaded[i] = LoadScenario(spec.file, spec.name, spec.sets, points[i].overrides);
    } catch (const InputError& e) {
      errors[i] = e.what();
    }
  });
  for (const std::string& e : errors)
    if (!e.empty()) throw InputError(e);

  SweepResult result;
  result.columns = SweepColumns(spec);
  const std::string provenance = ProvenanceLine(loaded);
  ordered_json manifest = Manifest(spec, result.columns, all, provenance);
  if (o.shard.count > 1) manifest["shard"] = {{"index", o.shard.index}, {"count", o.shard.count}};
  const fs::path dir(out_dir), manifest_path = dir / "sweep.json";
  if (o.existing == ExistingOutput::kResume && fs::exists(manifest_path) && ReadJson(manifest_path) != manifest)
    throw InputError("-o " + out_dir + ": holds a different sweep, another shard of it, or one by another vfsim "
                     "build than this command's: not resumed (allowed: the same command, or --force to replace it)");
  PrepareOutputDir(out_dir, "-o", o.existing);
  WriteJson(manifest_path, manifest);

  std::map<std::string, std::shared_ptr<const RobotModel>> robots;  // one model per distinct robot
  std::vector<std::shared_ptr<const RobotModel>> robot_of;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Scenario& s = *loaded[i];
    // The resolved `robot` section (model, tool, EE->TCP) is what makes a model.
    YAML::Emitter robot_section;
    robot_section << s.resolved["robot"];
    const std::string key = robot_section.c_str();
    if (!robots.count(key)) robots[key] = LoadRobot(s);
    robot_of.push_back(robots[key]);
    result.runs.push_back(SweepRun{points[i], std::move(s), {}});
  }
  // --resume: a point whose summary says completed, beside the same resolved scenario, is kept.
  std::size_t kept = 0;
  for (SweepRun& r : result.runs) {
    const fs::path point = dir / r.point.dir_name;
    if (o.existing != ExistingOutput::kResume || !fs::exists(point / "summary.json")) continue;
    std::ifstream in(point / "scenario.yaml");
    std::stringstream text;
    text << in.rdbuf();
    // The point as this command would run it: with its law from code, if any,
    // whose source must be hashed to be the same (unhashed: run again).
    r.resumed = ReadSummary((point / "summary.json").string()).status == RunStatus::kCompleted &&
                text.str() == ResolvedScenarioText(WithLaw(r.scenario, o.law)) && !(o.law && o.law->code_sha256.empty());
    kept += r.resumed;
  }
  Progress progress(result.runs.size(), o);
  progress.Resumed(kept);
  ParallelFor(result.runs.size(), o.jobs, o.stop, [&](std::size_t i) {
    SweepRun& r = result.runs[i];
    if (!r.resumed) {
      fs::remove_all(dir / r.point.dir_name);  // nothing of an older attempt stays beside the new run
      r.outcome = RunScenario(r.scenario, *robot_of[i], (dir / r.point.dir_name).string(), o.stop, nullptr, o.law);
      r.ran = true;
    }
    progress.Done(r);
  });
  progress.Finish();
  for (const SweepRun& r : result.runs) result.rows.push_back(ReadRow(dir, r.point));
  WriteCsv(dir / "sweep.csv", provenance, result.columns, result.rows);
  return result;
}

std::vector<SweepPoint> ReadSweepPoints(const std::string& dir, std::vector<std::string>* columns) {
  const fs::path path = fs::path(dir) / "sweep.json";
  return PointsOf(ReadJson(path), path, columns);
}

std::vector<SweepRow> MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir,
                                  ExistingOutput existing, std::vector<std::string>* columns, bool allow_missing) {
  std::optional<ordered_json> sweep;
  std::vector<std::string> shard_of;
  int count = 0;
  for (const std::string& d : dirs) {
    ordered_json m = ReadJson(fs::path(d) / "sweep.json");
    const int n = m["shard"].is_null() ? 1 : m["shard"].value("count", 0);
    const int k = m["shard"].is_null() ? 0 : m["shard"].value("index", -1);
    m["shard"] = nullptr;
    if (!sweep) {
      sweep = m;
      count = n;
      shard_of.assign(static_cast<std::size_t>(std::max(n, 1)), "");
    } else if (m != *sweep || n != count) {
      throw InputError(d + ": a shard of another sweep than " + dirs.front() +
                       " (allowed: the shard folders of one `vfsim sweep ... --shard K/N` command, one vfsim build)");
    }
    if (k < 0 || k >= count) throw InputError(d + "/sweep.json: shard " + std::to_string(k) + " (allowed: 0 to N-1)");
    if (!shard_of[static_cast<std::size_t>(k)].empty())
      throw InputError(d + ": shard " + std::to_string(k) + "/" + std::to_string(count) + " again (also " +
                       shard_of[static_cast<std::size_t>(k)] + "; allowed: each shard once)");
    shard_of[static_cast<std::size_t>(k)] = d;
  }
  for (int k = 0; k < count; ++k)
    if (shard_of[static_cast<std::size_t>(k)].empty())
      throw InputError("shard " + std::to_string(k) + "/" + std::to_string(count) +
                       " is missing (allowed: every shard's folder once)");
  for (const std::string& d : dirs)
    if (fs::exists(out_dir) && fs::equivalent(d, out_dir))
      throw InputError("-o " + out_dir + ": is one of the shards (allowed: a new folder)");
  const std::vector<SweepPoint> points = PointsOf(*sweep, fs::path(dirs.front()) / "sweep.json", columns);
  // Every point's row from its shard, read once, before anything is written:
  // the merge says which summaries are missing, and refuses points run with
  // other code than the rest.
  std::vector<SweepRow> rows;
  std::vector<fs::path> from;  // each point's folder in its shard
  std::vector<std::string> missing;
  std::map<std::string, std::string> code_of;  // code -> a point that ran with it
  for (std::size_t i = 0; i < points.size(); ++i) {
    const fs::path shard = shard_of[i % static_cast<std::size_t>(count)];
    rows.push_back(ReadRow(shard, points[i]));
    from.push_back(shard / points[i].dir_name);
    if (!rows.back().ran) missing.push_back(from.back().string());
    else code_of.emplace(rows.back().summary.code, from.back().string());
  }
  if (!missing.empty() && !allow_missing) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 5; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 5) list += ", ... (" + std::to_string(missing.size()) + " in all)";
    throw InputError(std::to_string(missing.size()) + " of " + std::to_string(points.size()) +
                     " points have no summary.json: " + list +
                     " (allowed: run their shard again with `vfsim sweep ... --resume`, or `--allow-missing` to "
                     "merge them as not_run)");
  }
  // One code for every point: shards run with another plugin (or law) are not one sweep.
  if (code_of.size() > 1) {
    std::string list;
    for (const auto& [code, point] : code_of) list += (list.empty() ? "" : "; ") + point + ": " + (code.empty() ? "the scenario's law" : code);
    throw InputError("the shards' points ran with different code (" + list +
                     ") (allowed: shards run with the same plugin or law; run the odd shard again with --resume)");
  }
  PrepareOutputDir(out_dir, "-o", existing);
  const fs::path out(out_dir);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (fs::exists(from[i])) fs::copy(from[i], out / points[i].dir_name, fs::copy_options::recursive);
  WriteJson(out / "sweep.json", *sweep);
  WriteCsv(out / "sweep.csv", (*sweep)["provenance"].get<std::string>(), *columns, rows);
  return rows;
}

void PrintSweepTable(const std::vector<std::string>& columns, const std::vector<SweepRow>& rows, std::ostream& out) {
  std::map<std::vector<std::string>, std::vector<const SweepRow*>> groups;
  std::vector<std::vector<std::string>> order;
  for (const SweepRow& r : rows) {
    if (!r.ran) continue;
    if (!groups.count(r.point.values)) order.push_back(r.point.values);
    groups[r.point.values].push_back(&r);
  }
  for (const std::string& c : columns) out << c << "  ";
  out << "runs  faults  ";
  for (const RunFlag& f : RunFlags()) out << f.column << "  ";
  out << "mean_pos_mm  mean_ori_deg  max_pos_mm  max_ori_deg\n";
  for (const auto& key : order) {
    std::vector<double> pos, ori, maxp, maxo;
    int faults = 0;
    std::vector<int> flagged(RunFlags().size(), 0);  // runs with each flag
    for (const SweepRow* r : groups[key]) {
      const SummaryDigest& d = r->summary;
      pos.push_back(d.mean_pos_mm), ori.push_back(d.mean_ori_deg);
      maxp.push_back(d.max_pos_mm), maxo.push_back(d.max_ori_deg);
      faults += d.status != RunStatus::kCompleted;
      for (std::size_t i = 0; i < flagged.size(); ++i) flagged[i] += d.flags[i] != 0;
    }
    for (const std::string& v : key) out << v << "  ";
    out << groups[key].size() << "  " << faults << "  ";
    for (int n : flagged) out << n << "  ";
    out << PlusMinus(Of(pos), 4) << "  "
        << PlusMinus(Of(ori), 5) << "  " << Fixed(Of(maxp).mean, 4) << "  " << Fixed(Of(maxo).mean, 5)
        << "\n";
  }
}

}  // namespace vfsim
