// Running one scenario, and sweeps of them.
#include "tools/vfsim/experiment.h"

#include "tools/vfsim/parallel.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace vfsim {

namespace fs = std::filesystem;

namespace {

// Hands every call to two sinks, the log first.
class TeeSink : public TickSink {
 public:
  TeeSink(TickSink* a, TickSink* b) : a_(a), b_(b) {}
  void OnTick(const TickRecord& r) override {
    a_->OnTick(r);
    if (b_) b_->OnTick(r);
  }
  void OnState(double t, const mjData* d) override {
    a_->OnState(t, d);
    if (b_) b_->OnState(t, d);
  }

 private:
  TickSink *a_, *b_;
};

}  // namespace

ClosedLoop MakeClosedLoop(const Scenario& s, const RobotModel& robot) {
  std::unique_ptr<Controller> law =
      s.law ? s.law->Make(s.fixture, s.control) : std::make_unique<AdmittanceController>(s.fixture, s.control);
  return ClosedLoop(robot, s.loop, std::move(law), ToPose(s.target), s.q0, s.hand, s.seed);
}

RunOutcome RunScenario(const Scenario& s, const RobotModel& robot, const std::string& dir,
                       const std::atomic<bool>* stop, TickSink* also) {
  fs::create_directories(dir);
  {
    std::ofstream yaml(dir + "/scenario.yaml");
    YAML::Emitter e;
    e << s.resolved;
    yaml << "# Resolved by vfsim " VFSIM_VERSION ": every field, defaults filled.\n"
         << "# `vfsim run` on this file repeats the run exactly.\n"
         << e.c_str() << "\n";
  }
  RunOutcome out;
  if (!s.record_ticks) fs::remove(dir + "/ticks.csv");  // no stale log beside a new summary
  {
    TickLog log(s.record_ticks ? dir + "/ticks.csv" : "");
    ClosedLoop loop = MakeClosedLoop(s, robot);
    TeeSink tee(&log, also);
    out.result = loop.Run(s.duration_s, &tee, stop);
    out.metrics = log.metrics();
  }  // ticks.csv is complete before the summary says so
  WriteSummary(dir + "/summary.json", s, robot, out.result, out.metrics);
  std::ofstream(dir + "/timing.json") << "{\n  \"wall_time_s\": " << out.result.wall_time_s
                                      << ",\n  \"sim_time_s\": " << out.result.sim_time_s << "\n}\n";
  return out;
}

RunOutcome RunInMemory(const Scenario& s, const RobotModel& robot, const std::atomic<bool>* stop) {
  TickLog log("");
  ClosedLoop loop = MakeClosedLoop(s, robot);
  RunOutcome out;
  out.result = loop.Run(s.duration_s, &log, stop);
  out.metrics = log.metrics();
  return out;
}

void ParseSize(const std::string& text, const std::string& flag, int* width, int* height) {
  const std::string allowed = " (allowed: WxH, e.g. 1280x720, 16 to " +
                              std::to_string(OffscreenRenderer::kMaxSize) + " pixels a side)";
  int w = 0, h = 0, used = 0;
  if (std::sscanf(text.c_str(), "%dx%d%n", &w, &h, &used) != 2 || used != static_cast<int>(text.size()) ||
      w < 16 || h < 16 || w > OffscreenRenderer::kMaxSize || h > OffscreenRenderer::kMaxSize)
    throw InputError(flag + " " + text + allowed);
  *width = w;
  *height = h;
}

namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

std::unique_ptr<RunRenderer> PrepareRender(const Scenario& s, const RobotModel& robot, RenderRequest* req) {
  if (!req->video_path.empty() && !EndsWith(req->video_path, ".mp4"))
    throw InputError("--video " + req->video_path + ": not an .mp4 file name (allowed: *.mp4)");
  if (!req->still_path.empty() && !EndsWith(req->still_path, ".png"))
    throw InputError("--still " + req->still_path + ": not a .png file name (allowed: *.png)");
  if (!(req->fps >= 1 && req->fps <= 240))
    throw InputError("--fps " + ShortestDecimal(req->fps) + " (allowed: 1 to 240)");
  if (!req->video_path.empty() && (req->frame.width % 2 || req->frame.height % 2))
    throw InputError("--size " + std::to_string(req->frame.width) + "x" + std::to_string(req->frame.height) +
                     ": a video needs an even width and height (allowed: e.g. 1280x720)");
  if (!req->still_path.empty()) {
    if (req->still_at_s < 0) req->still_at_s = s.duration_s;
    if (req->still_at_s > s.duration_s)
      throw InputError("--at " + ShortestDecimal(req->still_at_s) + " (allowed: 0 to the scenario's duration_s, " +
                       ShortestDecimal(s.duration_s) + ")");
    // The last state a run shows is one step before its end.
    req->still_at_s = std::min(req->still_at_s, s.duration_s - robot.m()->opt.timestep);
  }
  if (req->frame.title.empty()) req->frame.title = s.name;
  {  // the camera, before any OSMesa: a bad name is bad input on any machine
    const std::vector<std::string> names = OffscreenRenderer::CameraNames(robot.m());
    if (std::find(names.begin(), names.end(), req->frame.camera) == names.end()) {
      std::string allowed;
      for (const std::string& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
      throw InputError("--camera " + req->frame.camera + " (allowed: " + allowed + ")");
    }
  }
  for (const std::string* path : {&req->video_path, &req->still_path}) {
    const fs::path parent = fs::path(*path).parent_path();
    if (!path->empty() && !parent.empty() && !fs::is_directory(parent))
      throw InputError(*path + ": no such folder " + parent.string());
  }
  auto r = std::make_unique<RunRenderer>(robot, s.fixture, req->frame);
  if (!req->video_path.empty()) r->StartVideo(req->video_path, req->fps);
  if (!req->still_path.empty()) r->RequestStill(req->still_path, req->still_at_s);
  return r;
}

RunResult RenderScenario(const Scenario& s, const RobotModel& robot, RunRenderer* renderer,
                         const RenderRequest& req, const std::atomic<bool>* stop) {
  ClosedLoop loop = MakeClosedLoop(s, robot);
  // A still alone needs the run only up to its time, and one step past it.
  const double duration = req.video_path.empty() && !req.still_path.empty()
                              ? std::min(s.duration_s, req.still_at_s + 2 * robot.m()->opt.timestep)
                              : s.duration_s;
  const RunResult result = loop.Run(duration, renderer, stop);
  renderer->Finish();
  return result;
}

Vary ParseVary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--vary " + text + ": expected key=v1,v2,... (allowed: a scenario key and its values)");
  Vary v{text.substr(0, eq), {}};
  int depth = 0;
  std::string cur;
  for (char c : text.substr(eq + 1)) {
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
  for (const std::string& value : v.values)
    if (value.empty()) throw InputError("--vary " + text + ": an empty value (allowed: v1,v2,...)");
  return v;
}

std::vector<SweepPoint> ExpandSweep(const std::vector<Vary>& varies, int trials, std::uint64_t seed) {
  std::vector<SweepPoint> points{SweepPoint{}};
  for (const Vary& v : varies) {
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
  std::vector<SweepPoint> out;
  for (const SweepPoint& p : points)
    for (int t = 0; t < trials; ++t) {
      SweepPoint q = p;
      q.seed = seed + t;
      q.overrides.push_back({"--trials", "seed=" + std::to_string(q.seed)});
      q.dir_name += (q.dir_name.empty() ? "" : "__") + std::string("seed=") + std::to_string(q.seed);
      out.push_back(q);
    }
  for (SweepPoint& p : out)  // keep folder names to letters, digits and = . _ -
    for (char& c : p.dir_name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '=' || c == '.' || c == '_' || c == '-')) c = '_';
  return out;
}


std::vector<SweepRun> RunSweep(const std::string& file, const std::string& name,
                               const std::vector<std::string>& sets, const std::vector<Vary>& varies,
                               int trials, int jobs, const std::string& out_dir, bool progress,
                               const std::atomic<bool>* stop) {
  // The base seed is the scenario's own, after the user's --set.
  const std::uint64_t seed = LoadScenario(file, name, sets).seed;
  const std::vector<SweepPoint> points = ExpandSweep(varies, trials, seed);
  // Load (and check) every point before anything is written; in parallel, as
  // each load parses the model and solves IK. The first bad point is reported.
  std::vector<std::optional<Scenario>> loaded(points.size());
  std::vector<std::string> errors(points.size());
  ParallelFor(points.size(), jobs, nullptr, [&](std::size_t i) {
    try {
      loaded[i] = LoadScenario(file, name, sets, points[i].overrides);
    } catch (const InputError& e) {
      errors[i] = e.what();
    }
  });
  for (const std::string& e : errors)
    if (!e.empty()) throw InputError(e);

  std::vector<SweepRun> runs;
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
    runs.push_back(SweepRun{points[i], std::move(s), {}});
  }
  fs::create_directories(out_dir);
  std::atomic<std::size_t> done{0};
  std::mutex print;
  ParallelFor(runs.size(), jobs, stop, [&](std::size_t i) {
    runs[i].outcome = RunScenario(runs[i].scenario, *robot_of[i], out_dir + "/" + runs[i].point.dir_name, stop);
    runs[i].ran = true;
    const std::size_t n = ++done;
    if (progress) {
      std::lock_guard<std::mutex> lock(print);
      std::fprintf(stderr, "\r[%zu/%zu] %s%s %-40s", n, runs.size(), ToString(runs[i].outcome.result.status),
                   runs[i].outcome.result.safety.fixture_violation_ticks ? " (fixture bound exceeded)" : "",
                   runs[i].point.dir_name.c_str());
      std::fflush(stderr);
    }
  });
  if (progress) std::fprintf(stderr, "\n");

  std::ofstream csv(out_dir + "/sweep.csv");
  csv << "run";
  for (const Vary& v : varies) csv << "," << v.key;
  csv << ",seed,status,fixture_violation_ticks,mean_pos_mm,max_pos_mm,mean_ori_deg,max_ori_deg,t_half_pos_s\n";
  for (const SweepRun& r : runs) {
    csv << r.point.dir_name;
    for (const std::string& v : r.point.values) csv << ",\"" << v << "\"";
    const RunMetrics& m = r.outcome.metrics;
    char buf[256];
    std::snprintf(buf, sizeof buf, ",%llu,%s,%ld,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                  static_cast<unsigned long long>(r.point.seed), ToString(r.outcome.result.status),
                  r.outcome.result.safety.fixture_violation_ticks, m.mean_pos_mm(), m.max_pos_mm, m.mean_ori_deg(),
                  m.max_ori_deg, m.t_half_pos_s);
    csv << (r.ran ? buf : std::string(",") + std::to_string(r.point.seed) + ",not_run,,,,,,\n");
  }
  return runs;
}

}  // namespace vfsim
