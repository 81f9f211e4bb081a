// What `vfsim live` is asked for on its command line.
#pragma once

#include <atomic>
#include <string>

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

}  // namespace vfsim
