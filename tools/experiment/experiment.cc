// Running one scenario, and sweeps of them.
#include "tools/experiment/experiment.h"

#include "tools/experiment/input_log.h"

#include "controller/boundary.h"
#include "controller/path.h"
#include "sim/kinematics.h"
#include "sim/render/camera_view.h"
#include "tools/experiment/parallel.h"
#include "tools/scenario/text_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>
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

std::unique_ptr<Controller> MakeLaw(const Scenario& s) {
  return s.law ? s.law->Make(s.fixture, s.control) : std::make_unique<AdmittanceController>(s.fixture, s.control);
}

ClosedLoop MakeClosedLoop(const Scenario& s, const RobotModel& robot, std::unique_ptr<Controller> law) {
  return ClosedLoop(robot, s.loop, law ? std::move(law) : MakeLaw(s), s.fixture, ToPose(s.target), s.q0, s.hand,
                    s.seed);
}

std::string ResolvedScenarioText(const Scenario& s) {
  YAML::Emitter e;
  e << s.resolved;
  std::string code;
  if (!s.plugin_path.empty())
    code += "# control.plugin's code: sha256 " + s.provenance.plugin_sha256 + ", built for vfsim " +
            s.provenance.plugin_built_for + "\n";
  if (!s.law_from.empty())
    code += "# the law, " + s.law_name + " from " + s.law_from + ", is not in this file: its source " +
            (s.law_code_sha256.empty() ? std::string("unhashed") : "sha256 " + s.law_code_sha256) + "\n";
  return std::string("# Resolved by vfsim " VFSIM_VERSION ": every field, defaults filled.\n") +
         (s.law_from.empty() ? "# `vfsim run` on this file repeats the run exactly.\n" : "") + code + e.c_str() +
         "\n";
}

namespace {

// The tick log's path in a run folder as the scenario's record block asks
// ("" for none), with any other run's log removed: no stale log beside a new
// summary (TickLog writes the .npy sidecar anew).
std::string TickLogPath(const Scenario& s, const std::string& dir) {
  const std::string ticks = dir + "/" + TicksFileName(s.record_format);
  for (const char* stale : {"/ticks.csv", "/ticks.npy", "/ticks.npy.json"})
    if (!s.record_ticks || ticks != dir + stale) fs::remove(dir + stale);
  return s.record_ticks ? ticks : "";
}

void WriteSummaryAndTiming(const std::string& dir, const Scenario& s, const RobotModel& robot,
                           const RunOutcome& out) {
  WriteSummary(dir + "/summary.json", s, robot, out.result, out.metrics);
  const nlohmann::ordered_json timing = {{"wall_time_s", out.result.wall_time_s}, {"sim_time_s", out.result.sim_time_s}};
  WriteTextFile(dir + "/timing.json", timing.dump(2) + "\n");
}

}  // namespace

Scenario WithLaw(Scenario s, const CodeLaw* law) {
  if (law) s.law_name = law->name, s.law_from = law->from, s.law_code_sha256 = law->code_sha256;
  return s;
}

RunOutcome RunScenario(const Scenario& given, const RobotModel& robot, const std::string& dir,
                       const std::atomic<bool>* stop, TickSink* also, const CodeLaw* law) {
  const Scenario s = WithLaw(given, law);  // what the summary calls the law
  fs::create_directories(dir);
  WriteTextFile(dir + "/scenario.yaml", ResolvedScenarioText(s));
  RunOutcome out;
  {
    TickLog log(TickLogPath(s, dir), s.robot_names.joints);
    ClosedLoop loop = MakeClosedLoop(s, robot, law ? law->make(given) : nullptr);
    TeeSink tee(&log, also);
    out.result = loop.Run(s.duration_s, &tee, stop);
    out.metrics = log.metrics();
    log.Close();  // the tick log is complete (or the run says it is not) before the summary says so
  }
  WriteSummaryAndTiming(dir, s, robot, out);
  return out;
}

RunOutcome RunWithInput(const Scenario& given, const RobotModel& robot, HandInput* input, const std::string& dir,
                        const std::atomic<bool>* stop, TickSink* also, const std::atomic<bool>* interrupt) {
  Scenario s = given;
  const bool record = !dir.empty();  // empty: nothing written
  if (record) fs::create_directories(dir);
  RunOutcome out;
  {
    TickLog log(record ? TickLogPath(s, dir) : "", s.robot_names.joints);  // as record.ticks and .format say
    InputLog recorder(input, record ? dir + "/input.csv" : "", robot.m()->opt.timestep, s.control.mode);
    ClosedLoop loop = MakeClosedLoop(s, robot);
    loop.SetHandInput(&recorder);
    TeeSink tee(&log, also);
    out.result = loop.Run(s.duration_s, &tee, stop);
    out.metrics = log.metrics();
    log.Close();
    recorder.Close();
  }
  // Ended by its user (not a signal): the run's own end, every row kept.
  if (out.result.status == RunStatus::kInterrupted && !(interrupt && *interrupt))
    out.result.status = RunStatus::kCompleted;
  // As long as it lasted: the run's steps over the physics rate, which a
  // replay turns back into the same number of steps.
  s.duration_s = static_cast<double>(out.result.steps) * robot.m()->opt.timestep;
  s.resolved["duration_s"] = ShortestDecimal(s.duration_s);
  if (!record) return out;
  WriteTextFile(dir + "/scenario.yaml", ResolvedScenarioText(s));
  WriteSummaryAndTiming(dir, s, robot, out);
  return out;
}

RunOutcome RunInMemory(const Scenario& s, const RobotModel& robot, const std::atomic<bool>* stop, TickSink* also,
                       std::unique_ptr<Controller> law) {
  TickLog log("");
  ClosedLoop loop = MakeClosedLoop(s, robot, std::move(law));
  TeeSink tee(&log, also);
  RunOutcome out;
  out.result = loop.Run(s.duration_s, &tee, stop);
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
    throw InputError(req->names.video + " " + req->video_path + ": not an .mp4 file name (allowed: *.mp4)");
  if (!req->still_path.empty() && !EndsWith(req->still_path, ".png"))
    throw InputError(req->names.still + " " + req->still_path + ": not a .png file name (allowed: *.png)");
  if (!(req->fps >= 1 && req->fps <= 240))
    throw InputError(req->names.fps + " " + ShortestDecimal(req->fps) + " (allowed: 1 to 240)");
  if (!req->video_path.empty() && (req->frame.width % 2 || req->frame.height % 2))
    throw InputError(req->names.size + " " + std::to_string(req->frame.width) + "x" + std::to_string(req->frame.height) +
                     ": a video needs an even width and height (allowed: e.g. 1280x720)");
  if (!req->still_path.empty()) {
    if (req->still_at_s < 0) req->still_at_s = s.duration_s;
    if (req->still_at_s > s.duration_s)
      throw InputError(req->names.at + " " + ShortestDecimal(req->still_at_s) + " (allowed: 0 to the scenario's duration_s, " +
                       ShortestDecimal(s.duration_s) + ")");
    // The last state a run shows is one step before its end.
    req->still_at_s = std::min(req->still_at_s, s.duration_s - robot.m()->opt.timestep);
  }
  if (req->frame.title.empty()) req->frame.title = s.name;
  {  // the camera, before any OSMesa: a bad name is bad input on any machine
    std::vector<std::string> names = OffscreenRenderer::CameraNames(robot.m());
    names.insert(names.begin(), kWorkspaceCamera);
    if (std::find(names.begin(), names.end(), req->frame.camera) == names.end()) {
      std::string allowed;
      for (const std::string& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
      throw InputError(req->names.camera + " " + req->frame.camera + " (allowed: " + allowed + ")");
    }
    const bool free = req->frame.camera == "free" || req->frame.camera == kWorkspaceCamera;
    const bool aimed = req->look_at || req->distance_m || req->azimuth_deg || req->elevation_deg;
    if (aimed && !free)
      throw InputError(req->names.look_at + ", " + req->names.distance + ", " + req->names.azimuth + " and " +
                       req->names.elevation + " aim a free camera, not the model's camera " + req->frame.camera +
                       " (allowed: " + req->names.camera + " free or " + kWorkspaceCamera + ")");
    if (req->distance_m && !(*req->distance_m > 0.01 && *req->distance_m <= 100))
      throw InputError(req->names.distance + " " + ShortestDecimal(*req->distance_m) + " (allowed: 0.01 to 100 m)");
    if (req->elevation_deg && !(*req->elevation_deg >= -90 && *req->elevation_deg <= 90))
      throw InputError(req->names.elevation + " " + ShortestDecimal(*req->elevation_deg) + " (allowed: -90 to 90 deg)");
    if (req->azimuth_deg && !std::isfinite(*req->azimuth_deg))
      throw InputError(req->names.azimuth + ": not a number (allowed: degrees)");
    if (req->look_at && !req->look_at->allFinite())
      throw InputError(req->names.look_at + ": not numbers (allowed: X,Y,Z in m)");
    if (free) {
      FreeView v;
      const double azimuth = req->azimuth_deg.value_or(v.azimuth_deg), elevation = req->elevation_deg.value_or(v.elevation_deg);
      v = FrameWorkspace(WorkspacePoints(s, robot), robot.m()->vis.global.fovy,
                         static_cast<double>(req->frame.width) / req->frame.height, azimuth, elevation);
      if (req->look_at) v.lookat = *req->look_at;
      if (req->distance_m) v.distance_m = *req->distance_m;
      req->frame.view = v;
      req->frame.camera = "free";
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

std::vector<Vec3> WorkspacePoints(const Scenario& s, const RobotModel& robot) {
  DataPtr d = robot.MakeData();
  const Transform start = ForwardKinematics(robot, s.q0, d.get());
  std::vector<Vec3> points{s.target.p, start.p};
  // The arm at its start, every link, so that a compact arm's links frame
  // the picture instead of filling it (the Panda's did, hiding the TCP trace).
  for (const Vec3& p : BodyOrigins(robot, d.get())) points.push_back(p);
  if (s.hand) {
    Vec3 at = start.p;  // a stroke goes out and back: its far end
    for (const HandSegment& seg : s.hand->script)
      if (seg.motion == HandMotion::kStroke) points.push_back(at + seg.amplitude_m * seg.direction_B.normalized());
  }
  const Mat3 R_tar = s.target.R;
  if (const Path* path = s.fixture.path()) {
    for (const Vec3& v : path->vertices()) points.push_back(path->frame() == UnitFrame::kTarget ? Vec3(s.target.p + R_tar * v) : v);
  }
  for (const Boundary& b : s.fixture.boundaries()) {
    const BoundarySpec& spec = b.spec();
    const Vec3 p = spec.frame == UnitFrame::kTarget ? Vec3(s.target.p + R_tar * spec.point_m) : spec.point_m;
    // A plane or an axis: its foot nearest the target; a ball: its centre.
    if (spec.shape == BoundaryShape::kSphere) points.push_back(p);
  }
  return points;
}

RunResult RenderScenario(const Scenario& s, const RobotModel& robot, RunRenderer* renderer,
                         const RenderRequest& req, const std::atomic<bool>* stop, const CodeLaw* law) {
  ClosedLoop loop = MakeClosedLoop(s, robot, law ? law->make(s) : nullptr);
  // A still alone needs the run only up to its time, and one step past it.
  const double duration = req.video_path.empty() && !req.still_path.empty()
                              ? std::min(s.duration_s, req.still_at_s + 2 * robot.m()->opt.timestep)
                              : s.duration_s;
  const RunResult result = loop.Run(duration, renderer, stop);
  renderer->Finish();
  return result;
}

}  // namespace vfsim
