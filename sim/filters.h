// Digital Butterworth filters on 6-vectors, designed by the bilinear transform
// with the cut-off prewarped (so that the digital -3 dB point is the cut-off):
// the sensor chain's low-pass at the tick rate (Sec. 2's "filtering") and the
// ring monitor's high-pass. Pure arithmetic; state starts at zero.
#pragma once

#include <vector>

#include "controller/spatial.h"

namespace vfsim {

// One second-order section, y = b0 x + b1 x1 + b2 x2 - a1 y1 - a2 y2, on each
// of six components.
struct Biquad6 {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
  Vec6 x1 = Vec6::Zero(), x2 = Vec6::Zero(), y1 = Vec6::Zero(), y2 = Vec6::Zero();
  Vec6 Filter(const Vec6& x);
};

// A Butterworth filter of order 1 to 8 as a cascade of sections; off (it
// passes its input exactly) when fc_hz <= 0.
class Butterworth6 {
 public:
  enum class Kind { kLowpass, kHighpass };
  Butterworth6() = default;
  // fc is held below 0.499 fs.
  Butterworth6(Kind kind, int order, double fc_hz, double fs_hz);
  Vec6 Filter(const Vec6& x);
  bool on() const { return !sections_.empty(); }

 private:
  std::vector<Biquad6> sections_;
};

}  // namespace vfsim
