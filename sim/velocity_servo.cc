// Joint-velocity PI servo.
#include "sim/velocity_servo.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/kinematics.h"

namespace vfsim {

ServoGains ServoGainsFromModel(const RobotModel& robot, const Vec6j& q_ref,
                               const ServoConfig& config, mjData* d) {
  const mjModel* m = robot.m();
  SetJointPositions(robot, q_ref, d);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);  // joint-space inertia, armature included
  std::vector<mjtNum> M(m->nv * m->nv);
  mj_fullM(m, M.data(), d->qM);
  ServoGains g;
  for (int j = 0; j < kNumJoints; ++j) {
    const int dof = robot.dof_adr(j);
    g.kp[j] = M[dof * m->nv + dof] * 2 * kPi * config.bandwidth_hz;
    g.ki[j] = g.kp[j] * 2 * kPi * config.integral_corner_hz;
  }
  return g;
}

VelocityServo::VelocityServo(const ServoGains& gains, const Vec6j& tau_max_Nm, double dt_s,
                             const Vec6j& reference_scale, const Vec6j& reference_offset)
    : gains_(gains), tau_max_(tau_max_Nm), dt_(dt_s), reference_scale_(reference_scale),
      reference_offset_(reference_offset) {}

Vec6j VelocityServo::Update(const Vec6j& qdot_cmd, const Vec6j& qdot) {
  const Vec6j error = qdot_cmd.cwiseProduct(reference_scale_) + reference_offset_ - qdot;
  Vec6j tau;
  for (int j = 0; j < kNumJoints; ++j) {
    const double grown = integral_[j] + error[j] * dt_;
    const double t = gains_.kp[j] * error[j] + gains_.ki[j] * grown;
    if (std::abs(t) <= tau_max_[j]) {
      integral_[j] = grown;
      tau[j] = t;
    } else {
      tau[j] = std::clamp(gains_.kp[j] * error[j] + gains_.ki[j] * integral_[j], -tau_max_[j],
                          tau_max_[j]);
    }
  }
  return tau;
}

}  // namespace vfsim
