// `vfsim live`: be the hand. The scenario's closed loop (the same as `vfsim
// run`: physics, servo, sensor chain, law, limits) paced to the wall clock in
// a thread of its own, the hand replaced by a device's input, and a window
// (GLFW, MuJoCo's renderer; never OSMesa, which only the offscreen renderer
// opens) that shows the run as `vfsim render` draws it. README, "Be the hand".
#pragma once

#include <atomic>
#include <string>

#include "tools/scenario/scenario.h"

namespace vfsim {

struct LiveOptions {
  std::string device = "mouse";         // mouse | stream | gamepad | spacemouse (tools/live/*.h)
  std::string stream = "udp:47500";     // the stream's address (tools/live/stream.h)
  std::string record_dir;               // a run folder with input.csv; empty: none
  double duration_s = 0;                // > 0: the session ends after this much run time
  int width = 1280, height = 720;
  std::string screenshot;               // a PNG of the window's last frame, at the end
  const std::atomic<bool>* interrupt = nullptr;  // set (Ctrl-C): the session ends as by Esc
};

// The keys and the mouse, for --help and F1.
const char* LiveBindings();

// Runs a session until the window closes (Esc, Q) or duration_s; returns the
// exit code (0; 3 if the run faulted). Throws InputError for what is missing
// (no display, no device), with the message to print, exit 2.
int RunLive(const Scenario& s, const LiveOptions& options);

}  // namespace vfsim
