// What held the arm back during a run. None of these stops a run: they are
// how it stays safe while going on (a fixture violation stops it only with
// LoopConfig::stop_on_violation).
#pragma once

#include <limits>
#include <vector>

#include "sim/ring_monitor.h"

namespace vfsim {

// An event counted over a run, with the run time of its first (-1: never).
struct SafetyEvent {
  long count = 0;
  double first_s = -1;
  void Note(double t) {
    if (++count == 1) first_s = t;
  }
};

struct SafetyRecord {
  // An input from outside the loop (a replay or a live device): the steps
  // its wrench was cut to the effort caps.
  SafetyEvent input_capped;
  SafetyEvent twist_limited;      // ticks the controller's twist limits scaled the command
  SafetyEvent speed_limited;      // ticks a joint's speed limit scaled it
  long limited_ticks = 0;         // either of the two
  SafetyEvent joint_limit;        // ticks a joint approaching a position limit scaled it
  int first_limit_joint = -1;     // which joint, the first time
  SafetyEvent near_singular;      // ticks the Jacobian's sigma_min was below the DLS threshold
  double min_sigma = -1;          // the smallest sigma_min seen
  double target_jump_s = -1;      // when an injected target jump happened
  SafetyEvent fixture_violation;  // ticks |e_Vp| or |e_Vr| was beyond the fixture's bound
  double peak_violation_pos_m = 0, peak_violation_ori_rad = 0;  // the largest errors while beyond it
  double max_tcp_speed_mps = 0;   // the measured TCP speed (J qdot), largest at a tick
  double max_tcp_angular_radps = 0;
  RingRecord ring;                // the commanded twist above the hand's band: did the loop ring?
  // The law's own error against the loop's measurement, on ticks where the
  // law reported one: ticks beyond the tolerance, and the largest gap.
  long law_error_reported_ticks = 0;
  SafetyEvent law_error_mismatch;
  double max_law_error_gap_pos_m = 0, max_law_error_gap_ori_rad = 0;
  // Ticks the safety net limited the law's twist (beyond the limits it commanded).
  SafetyEvent net_limited;
  // Per boundary of the fixture, in order: the ticks at or past it (and the
  // first), the deepest it was passed and the closest the TCP came (m;
  // negative past it).
  struct BoundaryContact {
    SafetyEvent contact;
    double deepest_m = 0;
    double closest_m = std::numeric_limits<double>::infinity();
  };
  std::vector<BoundaryContact> boundaries;
  // The tool on tissue (the model's tissue geoms): ticks in contact (and the
  // first), the largest contact force (N) and the deepest the tool went (m).
  SafetyEvent tissue_contact;
  double max_tissue_force_N = 0, max_tissue_depth_m = 0;
};

// A law's reported error counts as differing from the measured one beyond
// these (m, rad): far above the rounding of the same computation, far below
// any error a table reports.
inline constexpr double kLawErrorTolerance_m = 1e-6, kLawErrorTolerance_rad = 1e-6;

}  // namespace vfsim
