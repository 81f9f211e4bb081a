// The metrics of a run, tick by tick.
#include "tools/experiment/run_metrics.h"

#include <algorithm>
#include <cmath>

#include "controller/units.h"

namespace vfsim {

void RunMetrics::Add(const TickRecord& r) {
  const double pos_mm = r.error.pos_m * 1e3;
  const double ori_deg = RadToDeg(r.error.ori_rad);
  if (ticks == 0) first_pos_mm = pos_mm, first_tcp_B = r.tcp_B.p_B;
  max_travel_mm = std::max(max_travel_mm, (r.tcp_B.p_B - first_tcp_B).norm() * 1e3);
  if (t_half_pos_s < 0 && ticks > 0 && first_pos_mm > 0 && pos_mm <= 0.5 * first_pos_mm) t_half_pos_s = r.t_s;
  last_pos_mm = pos_mm;
  ++ticks;
  sum_pos_mm += pos_mm;
  sum_ori_deg += ori_deg;
  max_pos_mm = std::max(max_pos_mm, pos_mm);
  max_ori_deg = std::max(max_ori_deg, ori_deg);
  max_hand_force_N = std::max(max_hand_force_N, r.hand_wrench_B.head<3>().norm());
  max_hand_torque_Nm = std::max(max_hand_torque_Nm, r.hand_wrench_B.tail<3>().norm());
  const double true_pos_mm = r.error_true.pos_m * 1e3, true_ori_deg = RadToDeg(r.error_true.ori_rad);
  sum_true_pos_mm += true_pos_mm;
  sum_true_ori_deg += true_ori_deg;
  max_true_pos_mm = std::max(max_true_pos_mm, true_pos_mm);
  max_true_ori_deg = std::max(max_true_ori_deg, true_ori_deg);
}

}  // namespace vfsim
