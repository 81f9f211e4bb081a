// Running a scenario: into a folder, in memory, or for pictures. (Sweeps of
// many: tools/experiment/sweep.h.)
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "sim/render/run_renderer.h"
#include "tools/experiment/run_output.h"
#include "tools/scenario/scenario.h"

namespace vfsim {

struct RunOutcome {
  RunResult result;
  RunMetrics metrics;
};

// The closed loop of a scenario on its model: its fixture and controller,
// its loop configuration, start, hand and seed. Every run is built here.
// `law` (null: the scenario's own, MakeLaw) replaces the scenario's law: one
// made in a program, or in Python (python/).
ClosedLoop MakeClosedLoop(const Scenario& s, const RobotModel& robot, std::unique_ptr<Controller> law = nullptr);
// The scenario's law: control.law, or the paper's.
std::unique_ptr<Controller> MakeLaw(const Scenario& s);

// scenario.yaml: the resolved scenario, every field, defaults filled, and in
// comments the code that is not in it: a law plugin's SHA-256 and mark, a
// law given in code (its source's SHA-256, or "unhashed"). `sweep --resume`
// keeps a point only when this text is the same.
std::string ResolvedScenarioText(const Scenario& s);

// A law given in code in place of the scenario's (a program's, Python's):
// how to make one for a run of a scenario, and what the summary calls it.
struct CodeLaw {
  std::function<std::unique_ptr<Controller>(const Scenario&)> make;
  std::string name;  // the summary's "law"
  std::string from;  // the summary's "law_from" (e.g. "python"): scenario.yaml alone does not repeat the run
  std::string code_sha256;  // its source file's SHA-256; empty: unhashed (a resumed sweep runs it again)
};

// s as run with `law` in place of its own (null: s as it is): what its
// summary and scenario.yaml call the law and where its code came from.
Scenario WithLaw(Scenario s, const CodeLaw* law);

// Runs s into dir (created): scenario.yaml (resolved), ticks.csv (if
// record.ticks), summary.json; and timing.json with the wall time, kept apart
// so that the other files are byte-identical for the same scenario and seed.
// `also` (may be null) sees every tick and state too: a renderer. It only
// reads, so the files are the same with it or without it. `law` (may be
// null) replaces the scenario's.
RunOutcome RunScenario(const Scenario& s, const RobotModel& robot, const std::string& dir,
                       const std::atomic<bool>* stop, TickSink* also = nullptr, const CodeLaw* law = nullptr);

// A run whose hand is `input` (a live device, not owned), until `stop` is set
// or s.duration_s: into dir as RunScenario, plus the input as it acted,
// step by step, in dir/input.csv. The scenario.yaml written says the
// duration the run lasted, so that it with `hand.replay: {file: input.csv}`
// repeats ticks.csv byte for byte (README, "Be the hand"). `stop` is the
// run's normal end (the user's Esc): the run then completed; only when
// `interrupt` (may be null: none) is set too was it interrupted (Ctrl-C).
RunOutcome RunWithInput(const Scenario& s, const RobotModel& robot, HandInput* input, const std::string& dir,
                        const std::atomic<bool>* stop, TickSink* also = nullptr,
                        const std::atomic<bool>* interrupt = nullptr);

// Runs s with nothing written: the result and the metrics, every tick to
// `also` (may be null), with `law` in place of the scenario's (null: its own).
RunOutcome RunInMemory(const Scenario& s, const RobotModel& robot, const std::atomic<bool>* stop = nullptr,
                       TickSink* also = nullptr, std::unique_ptr<Controller> law = nullptr);

// What the caller calls each field of a RenderRequest, for the messages
// that refuse it: the command line's flags, Python's keywords, ...
struct RenderFieldNames {
  std::string video = "video", still = "still", at = "at", fps = "fps", size = "size", camera = "camera",
              look_at = "look_at", distance = "distance", azimuth = "azimuth", elevation = "elevation";
};

// The camera that frames the scenario's workspace (the target, the start,
// the hand's strokes, the fixture and its boundaries): the default.
inline constexpr const char* kWorkspaceCamera = "workspace";

// Pictures of a run.
struct RenderRequest {
  std::string video_path;    // .mp4; empty: no video
  std::string still_path;    // .png; empty: no still
  double still_at_s = -1;    // run time of the still (s); < 0: the end of the run
  double fps = 30;
  FrameOptions frame;
  // A free camera's view, each part given or not: with camera "free" the
  // rest is the workspace's framing; with "workspace" these override it.
  std::optional<Vec3> look_at;  // m, base frame
  std::optional<double> distance_m, azimuth_deg, elevation_deg;
  RenderFieldNames names;    // in messages
};

// What the workspace camera frames: the target, the start TCP, the far ends
// of the hand's strokes, the drawn fixture and the boundaries' centres.
std::vector<Vec3> WorkspacePoints(const Scenario& s, const RobotModel& robot);

// "WxH", e.g. "1280x720": InputError naming `flag` and the allowed range.
void ParseSize(const std::string& text, const std::string& flag, int* width, int* height);

// Checks the request against the scenario and the model (InputError naming
// the field as req->names calls it, and the allowed values), then makes the renderer: RenderError if
// this machine cannot render (no OSMesa, no ffmpeg). Nothing is written yet.
std::unique_ptr<RunRenderer> PrepareRender(const Scenario& s, const RobotModel& robot, RenderRequest* req);

// Runs s with only the renderer watching (no result folder); a still stops
// the run at its time.
RunResult RenderScenario(const Scenario& s, const RobotModel& robot, RunRenderer* renderer,
                         const RenderRequest& req, const std::atomic<bool>* stop, const CodeLaw* law = nullptr);

}  // namespace vfsim
