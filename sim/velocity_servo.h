// The PA10 servo driver's inner loop (Sec. 5, Fig. 3): every 1538 Hz physics
// step it turns commanded joint velocities into joint torques. A PI loop per
// joint with finite gains and torque limits: tracking is good, not perfect,
// and gravity and friction (modelled in MJCF) are fought by the integrator,
// as on an arm without model-based feed-forward.
#pragma once

#include "sim/robot_model.h"

namespace vfsim {

struct ServoConfig {
  // Velocity-loop bandwidth: kp_j = M_jj(q_ref) * 2 pi bandwidth_hz, with
  // M_jj the joint's inertia (links + armature) at the reference pose.
  double bandwidth_hz = 50.0;
  // The integrator's corner: ki_j = kp_j * 2 pi integral_corner_hz.
  double integral_corner_hz = 10.0;
  // The driver's velocity reference is off by a factor (1 + eps_j) per joint,
  // eps_j uniform in +-this, drawn from the seed: a real arm does not move
  // exactly at the velocity it is told. Not published; 0 = exact. The paper
  // scenarios calibrate it on the uncompensated rows (scenarios/paper/README.md).
  double velocity_scale_error = 0.0;
  // ... and off by a constant offset_j per joint, uniform in +-this fraction
  // of the joint's rated speed, drawn from the seed: a velocity reference
  // whose zero is a fraction of its full scale off makes the arm creep when it
  // is told to stand still (sim/README.md). 0 = none.
  double velocity_offset_fraction = 0.0;
};

struct ServoGains {
  VecJ kp;  // N m s / rad
  VecJ ki;  // N m / rad
};

// Gains from the model's joint-space inertia at q_ref. `scratch` is clobbered.
ServoGains ServoGainsFromModel(const RobotModel& robot, const VecJ& q_ref,
                               const ServoConfig& config, mjData* scratch);

class VelocityServo {
 public:
  // The joints move at reference_scale .* qdot_cmd + reference_offset (by
  // default 1 and 0); every vector has one value per joint.
  VelocityServo(const ServoGains& gains, const VecJ& tau_max_Nm, double dt_s);
  VelocityServo(const ServoGains& gains, const VecJ& tau_max_Nm, double dt_s, const VecJ& reference_scale,
                const VecJ& reference_offset);

  // One physics step: torque (N m) for the commanded and measured joint
  // velocities (rad/s). The integrator holds still while the torque is at its
  // limit in the direction it would grow (anti-windup).
  VecJ Update(const VecJ& qdot_cmd, const VecJ& qdot);
  void Reset() { integral_.setZero(); }
  // Loads the integrator so the servo starts out producing tau_Nm, as a
  // servo driver holds the arm when its brakes release.
  void Preload(const VecJ& tau_Nm) { integral_ = tau_Nm.cwiseQuotient(gains_.ki); }
  const ServoGains& gains() const { return gains_; }

 private:
  ServoGains gains_;
  VecJ tau_max_;
  double dt_;
  VecJ reference_scale_;  // 1 + eps_j
  VecJ reference_offset_;  // offset_j (rad/s)
  VecJ integral_;  // integral of the velocity error (rad)
};

}  // namespace vfsim
