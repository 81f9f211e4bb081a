// Running scenarios: one into a folder, or a sweep of many in parallel, each
// with its own mjData and the model shared (read-only) between them.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "sim/render/run_renderer.h"
#include "tools/vfsim/run_output.h"
#include "tools/vfsim/scenario.h"

namespace vfsim {

struct RunOutcome {
  RunResult result;
  RunMetrics metrics;
};

// The closed loop of a scenario on its model: its fixture and controller,
// its loop configuration, start, hand and seed. Every run is built here.
ClosedLoop MakeClosedLoop(const Scenario& s, const RobotModel& robot);

// Runs s into dir (created): scenario.yaml (resolved), ticks.csv (if
// record.ticks), summary.json; and timing.json with the wall time, kept apart
// so that the other files are byte-identical for the same scenario and seed.
// `also` (may be null) sees every tick and state too: a renderer. It only
// reads, so the files are the same with it or without it.
RunOutcome RunScenario(const Scenario& s, const RobotModel& robot, const std::string& dir,
                       const std::atomic<bool>* stop, TickSink* also = nullptr);

// Runs s with nothing written: the result and the metrics only.
RunOutcome RunInMemory(const Scenario& s, const RobotModel& robot, const std::atomic<bool>* stop = nullptr);

// Pictures of a run, as the command line asks for them.
struct RenderRequest {
  std::string video_path;    // .mp4; empty: no video
  std::string still_path;    // .png; empty: no still
  double still_at_s = -1;    // run time of the still (s); < 0: the end of the run
  double fps = 30;
  FrameOptions frame;
};

// "WxH", e.g. "1280x720": InputError naming `flag` and the allowed range.
void ParseSize(const std::string& text, const std::string& flag, int* width, int* height);

// Checks the request against the scenario and the model (InputError naming
// the flag and the allowed values), then makes the renderer: RenderError if
// this machine cannot render (no OSMesa, no ffmpeg). Nothing is written yet.
std::unique_ptr<RunRenderer> PrepareRender(const Scenario& s, const RobotModel& robot, RenderRequest* req);

// Runs s with only the renderer watching (no result folder); a still stops
// the run at its time.
RunResult RenderScenario(const Scenario& s, const RobotModel& robot, RunRenderer* renderer,
                         const RenderRequest& req, const std::atomic<bool>* stop);

// One point of a sweep: its overrides and the name of its folder.
struct SweepPoint {
  std::vector<Override> overrides;  // the vary values and the seed, over the user's --set
  std::vector<std::string> values;  // the vary values, in --vary order
  std::uint64_t seed = 0;
  std::string dir_name;
};

struct Vary {
  std::string key;
  std::vector<std::string> values;
};
// "key=v1,v2,..."; commas inside [ ] or { } belong to a value.
Vary ParseVary(const std::string& text);

// The product of the values, `trials` seeds each (seed, seed+1, ...).
std::vector<SweepPoint> ExpandSweep(const std::vector<Vary>& varies, int trials, std::uint64_t seed);

struct SweepRun {
  SweepPoint point;
  Scenario scenario;
  RunOutcome outcome;
  bool ran = false;  // false: the sweep was stopped before this point ran
};

// Loads every point first (bad input: InputError, nothing written), then
// runs them on `jobs` threads into out_dir/<point>/ and writes out_dir/sweep.csv.
// `progress`: a line per finished run on stderr.
std::vector<SweepRun> RunSweep(const std::string& file, const std::string& name,
                               const std::vector<std::string>& sets, const std::vector<Vary>& varies,
                               int trials, int jobs, const std::string& out_dir, bool progress,
                               const std::atomic<bool>* stop);

}  // namespace vfsim
