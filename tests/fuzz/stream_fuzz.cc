// libFuzzer target for the stream device's parser and its order of messages
// (tools/live/stream.h): any bytes as datagrams (split at each '\n' that
// ends one), 1 us apart, from one of two senders (each datagram's first byte's low bit).
// A message is taken only within the caps and finite, and from a running
// stream only if its SEQ is newer than the last taken and not far ahead;
// anything else is a drop. A crash, a sanitizer report, a hang, a taken
// wrench beyond the caps or a SEQ taken out of that order is a bug. Run by
// tools/test for a bounded time.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "tools/live/stream.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  vfsim::SequenceGate gate;
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t last = 0;
  std::string last_source;
  bool have = false;
  std::size_t start = 0;
  for (int i = 0; start < all.size(); ++i) {
    std::size_t end = all.find('\n', start);
    end = end == std::string_view::npos ? all.size() : end + 1;
    const std::string_view d = all.substr(start, end - start);
    start = end;
    vfsim::WrenchMessage m;
    if (vfsim::ParseWrenchMessage(d, 20, 1.5, &m) != vfsim::StreamDrop::kNone) continue;
    if (!m.wrench_B.allFinite() || m.wrench_B.head<3>().norm() > 20 || m.wrench_B.tail<3>().norm() > 1.5)
      std::abort();
    const std::string source = (d.empty() || (d[0] & 1)) ? "a" : "b";
    const auto now = t0 + std::chrono::microseconds(i);  // 1 us apart: never silent long enough to reset
    if (gate.Check(m.seq, source, now) != vfsim::StreamDrop::kNone) continue;
    if (have && source == last_source && (m.seq <= last || m.seq - last > vfsim::kMaxStreamSeqAhead)) std::abort();
    gate.Take(m.seq, source, now);
    have = true, last = m.seq, last_source = source;
  }
  return 0;
}
