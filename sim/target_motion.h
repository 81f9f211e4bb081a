// A target that moves, as a patient breathes, and what the controller sees
// of it through a navigation system: the true pose at a run time, and the
// measured one (its rate, latency and noise).
#pragma once

#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "controller/spatial.h"

namespace vfsim {

// A target that moves, as a patient breathes, and what the controller sees
// of it: a navigation system's measurement (its rate, latency and noise).
struct TargetMotion {
  // True motion: p(t) = p_0 + amplitude_m sin(2 pi t / period_s).
  Vec3 amplitude_m = Vec3::Zero();
  double period_s = 4;
  // Measurement: samples of the true pose at nav_rate_hz (0: the true pose
  // every tick), each delivered nav_latency_s after it was taken, with white
  // noise of nav_noise_m per axis (drawn from the seed).
  double nav_rate_hz = 0;
  double nav_latency_s = 0;
  double nav_noise_m = 0;
  // Or a recorded track, as a navigation system delivers it: timestamped
  // offsets of the target from its pose (s, m, base frame), strictly
  // increasing in time. The rows are the measurements (their own rate): each
  // reaches the controller nav_latency_s after its time, with the noise; the
  // true target is the track interpolated linearly, held at its ends.
  std::vector<std::pair<double, Vec3>> track;
  bool moving() const { return amplitude_m.squaredNorm() > 0 || !track.empty(); }
  bool measured() const { return nav_rate_hz > 0 || !track.empty(); }
};

// Finite amplitude, a period > 0, rates, latency and noise >= 0.
bool Usable(const TargetMotion& motion);

// The target of one run: at rest at rest_B, moving and measured as the
// motion says. Measured draws its noise from its own stream (`seed`).
class TargetTracker {
 public:
  TargetTracker(const TargetMotion& motion, const Pose& rest_B, std::uint64_t seed)
      : motion_(motion), rest_B_(rest_B), rng_(seed) {}
  // Where the target is at run time t (at rest before t = 0).
  Pose True(double t) const;
  // What the navigation system has delivered by t: the newest sample, taken
  // nav_latency_s or more before, with its noise; the true pose when the
  // motion is not measured.
  Pose Measured(double t);
  // Moves the rest pose (an injected target jump); a sample held keeps its
  // value until the next.
  void Shift(const Vec3& d_B) { rest_B_.p_B += d_B; }

 private:
  TargetMotion motion_;
  Pose rest_B_;
  std::mt19937_64 rng_;
  long sample_ = std::numeric_limits<long>::min();  // the index of the sample held (none yet)
  Pose held_B_;                                      // and its value
};

}  // namespace vfsim
