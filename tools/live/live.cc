// vfsim live: the session (devices, the paced loop on its thread, the
// window, recording), over paced_loop.h and live_window.h.
#include "tools/live/live.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "controller/number_format.h"
#include "sim/kinematics.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/render/run_renderer.h"
#include "sim/render/window_view.h"
#include "tools/experiment/experiment.h"
#include "tools/live/gamepad.h"
#include "tools/live/live_window.h"
#include "tools/live/paced_loop.h"
#include "tools/live/spacemouse.h"
#include "tools/live/stream.h"

namespace vfsim {

using namespace live;  // NOLINT: the session's own parts

const char* LiveBindings() {
  return "Ctrl + left drag    push the handle (a spring to the cursor)\n"
         "Ctrl+Shift + drag   twist the handle\n"
         "left drag           rotate the view\n"
         "right drag          move the view (Shift: horizontally)\n"
         "scroll              zoom\n"
         "Space               pause / go on\n"
         "1 2 3 4             the law's mode: none, manual, autonomous, combined\n"
         "Backspace           back to the start (a new run, and recording)\n"
         "R                   stop recording / record a new take (DIR-2, DIR-3, ...)\n"
         "F1                  these keys\n"
         "Esc, Q              end the session (and its recording)";
}

int RunLive(const Scenario& scenario, const LiveOptions& o) {
  if (o.device != "mouse" && o.device != "stream" && o.device != "gamepad" && o.device != "spacemouse")
    throw InputError("--device " + o.device + " (allowed: mouse, stream, gamepad, spacemouse)");
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw InputError("live needs a display: DISPLAY is not set (run it in a desktop session, or under Xvfb: "
                     "xvfb-run -s '-screen 0 1280x720x24' vfsim live ...); the batch commands need none");
  glfwSetErrorCallback([](int, const char*) {});
  if (!glfwInit())
    throw InputError("live needs a display: cannot connect to DISPLAY=" + std::string(display) +
                     " (is the X server, or Xvfb, running?)");
  struct Terminate {
    ~Terminate() { glfwTerminate(); }
  } terminate;
  const Scenario s = scenario;
  const RobotModel& robot = *s.robot;
  std::unique_ptr<StreamServer> stream;
  if (o.device == "stream") {
    try {
      stream = std::make_unique<StreamServer>(StreamAddress::Parse(o.stream), s.loop.input_max_force_N,
                                              s.loop.input_max_torque_Nm);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--stream ") + e.what());
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
    std::fprintf(stderr, "vfsim live: the stream listens on %s\n", stream->address().ToString().c_str());
  }
  std::unique_ptr<Gamepad> gamepad;
  if (o.device == "gamepad") {
    std::string why;
    gamepad = Gamepad::OpenFirst(&why);
    if (!gamepad) throw InputError("--device gamepad: " + why);
    std::fprintf(stderr, "vfsim live: the gamepad is %s\n", gamepad->name().c_str());
  }
  std::unique_ptr<SpaceMouse> spacemouse;
  if (o.device == "spacemouse") {
    std::string why;
    spacemouse = SpaceMouse::Open(&why);
    if (!spacemouse) throw InputError("--device spacemouse: " + why);
  }
  Shared shared;
  PacedDevice device(&shared, stream.get(), gamepad.get(), spacemouse.get(), std::lround(1 / robot.timestep_s()),
                     std::lround(s.loop.control_rate_hz));
  WindowSink sink(&shared, stream.get(), robot);
  Scenario run = s;
  run.duration_s = o.duration_s > 0 ? o.duration_s : 36000;
  RunOutcome out;
  Window window(s, robot, &shared, o);
  std::exception_ptr failed;  // a run's error (a full disk under --record), rethrown here
  std::vector<std::string> takes;  // the folders recorded, in order
  std::thread physics([&] {
    std::string dir = o.record_dir;
    shared.recording = !dir.empty();
    for (int take = 1;;) {  // a run, and another from the start after each Backspace or R
      const bool recording = shared.recording;
      try {
        out = RunWithInput(run, robot, &device, recording ? dir : "", &shared.stop, &sink, o.interrupt);
      } catch (...) {
        failed = std::current_exception();
        break;
      }
      if (recording && (takes.empty() || takes.back() != dir)) takes.push_back(dir);
      if (!shared.restart.exchange(false)) break;
      if (shared.toggle_record.exchange(false)) {
        if (!shared.recording) {  // a new take, in a folder of its own
          do dir = o.record_dir + "-" + std::to_string(++take);
          while (std::filesystem::exists(dir));
        }
        shared.recording = !shared.recording;
      }
      std::lock_guard<std::mutex> lock(shared.mutex);
      shared.trace.clear(), shared.chart_error.clear(), shared.chart_force.clear();
      shared.have_tick = false;
      shared.mode_key = -1;
      shared.stop = false;
    }
    shared.done = true;
  });
  window.Loop();
  physics.join();
  if (failed) std::rethrow_exception(failed);
  const double wall = out.result.wall_time_s;
  std::printf("%s: %s after %.3f s of run time, real time %.3f x, %ld of %ld ticks missed their deadline, %.1f frames/s%s%s\n",
              s.name.c_str(), ToString(out.result.status), out.result.sim_time_s,
              wall > 0 ? out.result.sim_time_s / wall : 0.0, shared.missed.load(), out.result.ticks, window.fps(),
              takes.empty() ? "" : " -> ", takes.empty() ? "" : takes.back().c_str());
  if (takes.size() > 1) {
    std::string all;
    for (const std::string& t : takes) all += (all.empty() ? "" : ", ") + t;
    std::printf("recorded %zu takes: %s\n", takes.size(), all.c_str());
  }
  if (stream) {
    const StreamServer::Counts c = stream->counts();
    std::printf("stream: %ld messages taken in %ld stream(s); dropped %ld oversized, %ld malformed, %ld out of range, "
                "%ld stale, %ld too far ahead; %ld dead-man stops\n",
                c.taken, c.streams, c.oversized, c.malformed, c.out_of_range, c.stale, c.ahead, c.dead_man);
  }
  // Esc, Q or the window closed end a session as it should end (exit 0); a
  // fault or Ctrl-C / SIGTERM (an interruption) is 3, as for every command.
  return out.result.status == RunStatus::kCompleted ? 0 : 3;
}

}  // namespace vfsim
