// Eq. (19) over a run, as in Tables I-II: the metrics a run's ticks add up
// to, kept as the run goes (TickLog) and written to its summary.
#pragma once

#include "sim/closed_loop.h"

namespace vfsim {

// Eq. (19) over a run, as in Tables I-II.
struct RunMetrics {
  long ticks = 0;
  double sum_pos_mm = 0, max_pos_mm = 0;
  double sum_ori_deg = 0, max_ori_deg = 0;
  // For the k_d sweep (Fig. 5): the first and last position error, and when
  // it first fell to half the first (-1: never).
  double first_pos_mm = 0, last_pos_mm = 0, t_half_pos_s = -1;
  // The largest force and torque the hand put on the handle at a tick.
  double max_hand_force_N = 0, max_hand_torque_Nm = 0;
  // The farthest the TCP got from where it was at the first tick.
  double max_travel_mm = 0;
  Vec3 first_tcp_B = Vec3::Zero();
  // Against the true target (a moving one, measured by a navigation system).
  double sum_true_pos_mm = 0, max_true_pos_mm = 0, sum_true_ori_deg = 0, max_true_ori_deg = 0;
  double mean_pos_mm() const { return ticks ? sum_pos_mm / ticks : 0; }
  double mean_ori_deg() const { return ticks ? sum_ori_deg / ticks : 0; }
  void Add(const TickRecord& r);
};

}  // namespace vfsim
