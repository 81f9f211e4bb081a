// Running a sweep: every point loaded first, then this shard's points in parallel, resumed or replaced.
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
  const std::string provenance = SweepProvenance(loaded);
  ordered_json manifest = SweepManifest(spec, result.columns, all, provenance);
  if (o.shard.count > 1) manifest["shard"] = {{"index", o.shard.index}, {"count", o.shard.count}};
  const fs::path dir(out_dir), manifest_path = dir / "sweep.json";
  if (o.existing == ExistingOutput::kResume && fs::exists(manifest_path) && ReadSweepJson(manifest_path) != manifest)
    throw InputError("-o " + out_dir + ": holds a different sweep, another shard of it, or one by another vfsim "
                     "build than this command's: not resumed (allowed: the same command, or --force to replace it)");
  PrepareOutputDir(out_dir, "-o", o.existing);
  WriteSweepJson(manifest_path, manifest);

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
  for (const SweepRun& r : result.runs) result.rows.push_back(ReadSweepRow(dir, r.point));
  WriteSweepCsv(dir / "sweep.csv", provenance, result.columns, result.rows);
  return result;
}

}  // namespace vfsim
