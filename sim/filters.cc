// Butterworth sections by the bilinear transform.
#include "sim/filters.h"

#include <algorithm>
#include <cmath>

namespace vfsim {

Vec6 Biquad6::Filter(const Vec6& x) {
  const Vec6 y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
  x2 = x1, x1 = x, y2 = y1, y1 = y;
  return y;
}

Butterworth6::Butterworth6(Kind kind, int order, double fc_hz, double fs_hz) {
  if (!(fc_hz > 0) || order < 1) return;
  order = std::min(order, 8);
  const double K = std::tan(kPi * std::min(fc_hz, 0.499 * fs_hz) / fs_hz);  // prewarped
  const bool low = kind == Kind::kLowpass;
  // The analogue prototype's pole pairs, s^2 + s / Q + 1 with
  // 1 / Q = 2 sin((2k + 1) pi / (2 order)), and for an odd order one real pole.
  for (int k = 0; k < order / 2; ++k) {
    const double inv_q = 2 * std::sin((2 * k + 1) * kPi / (2 * order));
    const double n = 1 + K * inv_q + K * K;
    Biquad6 s;
    if (low) {
      s.b0 = s.b2 = K * K / n;
      s.b1 = 2 * s.b0;
    } else {
      s.b0 = s.b2 = 1 / n;
      s.b1 = -2 * s.b0;
    }
    s.a1 = 2 * (K * K - 1) / n;
    s.a2 = (1 - K * inv_q + K * K) / n;
    sections_.push_back(s);
  }
  if (order % 2) {  // 1 / (1 + s) or s / (1 + s)
    Biquad6 s;
    s.b0 = low ? K / (1 + K) : 1 / (1 + K);
    s.b1 = low ? s.b0 : -s.b0;
    s.a1 = (K - 1) / (1 + K);
    sections_.push_back(s);
  }
}

Vec6 Butterworth6::Filter(const Vec6& x) {
  Vec6 y = x;
  for (Biquad6& s : sections_) y = s.Filter(y);
  return y;
}

}  // namespace vfsim
