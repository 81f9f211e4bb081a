// The commanded twist above the hand's band.
#include "sim/ring_monitor.h"

#include <algorithm>
#include <cmath>

namespace vfsim {

RingMonitor::RingMonitor(const RingLimits& limits, double tick_rate_hz)
    : limits_(limits), tick_rate_hz_(tick_rate_hz),
      highpass_(Butterworth6::Kind::kHighpass, 4, limits.cutoff_hz, tick_rate_hz),
      window_ticks_(std::max(1L, std::lround(limits.window_s * tick_rate_hz))) {}

void RingMonitor::CloseWindow(long* windows, long* ringing, ChatterRecord* chatter) const {
  if (window_count_ == 0) return;
  const double n = static_cast<double>(window_count_);
  const double hf[2] = {std::sqrt(window_sum_sq_.head<3>().sum() / n), std::sqrt(window_sum_sq_.tail<3>().sum() / n)};
  const double command[2] = {std::sqrt(window_command_sq_.head<3>().sum() / n),
                             std::sqrt(window_command_sq_.tail<3>().sum() / n)};
  const double limit[2] = {limits_.linear_mps, limits_.angular_radps};
  ++*windows;
  *ringing += hf[0] > limit[0] || hf[1] > limit[1];
  bool chatters = false;
  for (int b = 0; b < 2; ++b) {
    if (hf[b] <= limit[b] || hf[b] <= limits_.chatter_share * command[b]) continue;
    chatters = true;
    if (chatter->t_s >= 0 && hf[b] / command[b] <= chatter->share()) continue;
    int k = 3 * b;
    for (int i = 3 * b; i < 3 * b + 3; ++i)
      if (window_sum_sq_[i] > window_sum_sq_[k]) k = i;
    chatter->t_s = static_cast<double>(ticks_ - window_count_) / tick_rate_hz_;
    chatter->frequency_hz = window_crossings_[k] * tick_rate_hz_ / (2 * n);
    chatter->hf_rms = hf[b];
    chatter->command_rms = command[b];
    chatter->angular = b == 1;
  }
  chatter->windows += chatters;
}

void RingMonitor::Add(const Vec6& twist) {
  const Vec6 hf = highpass_.Filter(twist);
  sum_sq_ += hf.cwiseAbs2();
  window_sum_sq_ += hf.cwiseAbs2();
  window_command_sq_ += twist.cwiseAbs2();
  for (int i = 0; i < 6; ++i) {
    const bool crossed = ticks_ > 0 && (hf[i] > 0) != (last_[i] > 0);
    crossings_[i] += crossed;
    window_crossings_[i] += crossed;
  }
  last_ = hf;
  ++ticks_;
  if (++window_count_ == window_ticks_) {
    CloseWindow(&windows_, &ringing_windows_, &chatter_);
    window_sum_sq_.setZero();
    window_command_sq_.setZero();
    window_crossings_.setZero();
    window_count_ = 0;
  }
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
  r.chatter = chatter_;
  CloseWindow(&r.windows, &r.ringing_windows, &r.chatter);  // the partial one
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
