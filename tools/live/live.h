// `vfsim live`: be the hand. The scenario's closed loop (the same as `vfsim
// run`: physics, servo, sensor chain, law, limits) paced to the wall clock in
// a thread of its own, the hand replaced by a device's input, and a window
// (GLFW, MuJoCo's renderer; never OSMesa, which only the offscreen renderer
// opens) that shows the run as `vfsim render` draws it. README, "Be the hand".
#pragma once

#include <atomic>
#include <string>

#include "tools/live/live_options.h"
#include "tools/scenario/scenario.h"

namespace vfsim {


// The keys and the mouse, for --help and F1.
const char* LiveBindings();

// Runs a session until the window closes (Esc, Q) or duration_s; returns the
// exit code (0; 3 if the run faulted). Throws InputError for what is missing
// (no display, no device), with the message to print, exit 2.
int RunLive(const Scenario& s, const LiveOptions& options);

}  // namespace vfsim
