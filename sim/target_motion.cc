// The target's motion and its navigation measurement.
#include "sim/target_motion.h"

#include <algorithm>
#include <cmath>

#include "controller/parameter_check.h"

namespace vfsim {

bool Usable(const TargetMotion& m) {
  return m.amplitude_m.allFinite() && IsPositive(m.period_s) && IsNonNegative(m.nav_rate_hz) &&
         IsNonNegative(m.nav_latency_s) && IsNonNegative(m.nav_noise_m);
}

Pose TargetTracker::True(double t) const {
  const TargetMotion& m = motion_;
  if (!m.moving() || t < 0) return rest_B_;
  Pose p = rest_B_;
  if (!m.track.empty()) {
    const auto& tr = m.track;
    const auto after = std::upper_bound(tr.begin(), tr.end(), t, [](double v, const auto& row) { return v < row.first; });
    if (after == tr.begin()) return p.p_B += tr.front().second, p;
    if (after == tr.end()) return p.p_B += tr.back().second, p;
    const auto& a = *(after - 1);
    const double u = (t - a.first) / (after->first - a.first);
    p.p_B += (1 - u) * a.second + u * after->second;
    return p;
  }
  p.p_B += m.amplitude_m * std::sin(2 * kPi * t / m.period_s);
  return p;
}

Pose TargetTracker::Measured(double t) {
  const TargetMotion& m = motion_;
  if (!m.measured()) return True(t);
  // The newest sample delivered by t: taken at t_k <= t - latency, t_k = k /
  // rate, or a track's row k.
  const double seen = t - m.nav_latency_s;
  long k;
  double t_k;
  if (!m.track.empty()) {
    const auto& tr = m.track;
    k = static_cast<long>(std::upper_bound(tr.begin(), tr.end(), seen, [](double v, const auto& row) { return v < row.first; }) -
                          tr.begin()) - 1;
    t_k = k < 0 ? tr.front().first : tr[static_cast<std::size_t>(k)].first;
  } else {
    k = static_cast<long>(std::floor(seen * m.nav_rate_hz + 1e-9));
    t_k = std::max(0.0, k / m.nav_rate_hz);
  }
  if (k != sample_) {
    sample_ = k;
    held_B_ = True(t_k);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (int i = 0; i < 3; ++i) held_B_.p_B[i] += m.nav_noise_m * noise(rng_);
  }
  return held_B_;
}

}  // namespace vfsim
