// The commanded twist above the hand's band.
#include "sim/ring_monitor.h"

#include <algorithm>
#include <cmath>

namespace vfsim {

RingMonitor::RingMonitor(const RingLimits& limits, double tick_rate_hz)
    : limits_(limits), tick_rate_hz_(tick_rate_hz),
      highpass_(Butterworth6::Kind::kHighpass, 4, limits.cutoff_hz, tick_rate_hz),
      window_ticks_(std::max(1L, std::lround(limits.window_s * tick_rate_hz))) {}

void RingMonitor::CloseWindow(long* windows, long* ringing) const {
  if (window_count_ == 0) return;
  const double n = static_cast<double>(window_count_);
  ++*windows;
  *ringing += std::sqrt(window_sum_sq_.head<3>().sum() / n) > limits_.linear_mps ||
              std::sqrt(window_sum_sq_.tail<3>().sum() / n) > limits_.angular_radps;
}

void RingMonitor::Add(const Vec6& twist) {
  const Vec6 hf = highpass_.Filter(twist);
  sum_sq_ += hf.cwiseAbs2();
  window_sum_sq_ += hf.cwiseAbs2();
  if (++window_count_ == window_ticks_) {
    CloseWindow(&windows_, &ringing_windows_);
    window_sum_sq_.setZero();
    window_count_ = 0;
  }
  for (int i = 0; i < 6; ++i) crossings_[i] += ticks_ > 0 && (hf[i] > 0) != (last_[i] > 0);
  last_ = hf;
  ++ticks_;
}

RingRecord RingMonitor::Record() const {
  RingRecord r;
  if (ticks_ == 0) return r;
  const double n = static_cast<double>(ticks_);
  r.hf_rms_linear_mps = std::sqrt(sum_sq_.head<3>().sum() / n);
  r.hf_rms_angular_radps = std::sqrt(sum_sq_.tail<3>().sum() / n);
  const double over_v = r.hf_rms_linear_mps / limits_.linear_mps, over_w = r.hf_rms_angular_radps / limits_.angular_radps;
  r.windows = windows_;
  r.ringing_windows = ringing_windows_;
  CloseWindow(&r.windows, &r.ringing_windows);  // the partial one
  r.rings = 2 * r.ringing_windows > r.windows;
  // The component carrying most of that block's high-frequency power: a sine
  // of f Hz crosses zero 2 f times a second.
  const int first = over_v >= over_w ? 0 : 3;
  int k = first;
  for (int i = first; i < first + 3; ++i)
    if (sum_sq_[i] > sum_sq_[k]) k = i;
  r.frequency_hz = crossings_[k] * tick_rate_hz_ / (2 * n);
  return r;
}

}  // namespace vfsim
