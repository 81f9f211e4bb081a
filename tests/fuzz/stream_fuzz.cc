// libFuzzer target for the stream device's parser (tools/live/stream.h): any
// bytes as a datagram. A message is taken only within the caps and finite;
// anything else is a drop. A crash, a sanitizer report, a hang or a taken
// wrench beyond the caps is a bug. Run by tools/test for a bounded time.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "tools/live/stream.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vfsim::WrenchMessage m;
  const std::string_view d(reinterpret_cast<const char*>(data), size);
  if (vfsim::ParseWrenchMessage(d, 20, 1.5, &m) == vfsim::StreamDrop::kNone &&
      (!m.wrench_B.allFinite() || m.wrench_B.head<3>().norm() > 20 || m.wrench_B.tail<3>().norm() > 1.5))
    std::abort();
  return 0;
}
