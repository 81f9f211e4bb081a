// Joint-velocity PI servo.
#include "sim/velocity_servo.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "controller/parameter_check.h"
#include "sim/kinematics.h"

namespace vfsim {

ServoGains ServoGainsFromModel(const RobotModel& robot, const VecJ& q_ref,
                               const ServoConfig& config, mjData* d) {
  const mjModel* m = robot.m();
  SetJointPositions(robot, q_ref, d);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);  // joint-space inertia, armature included
  std::vector<mjtNum> M(m->nv * m->nv);
  mj_fullM(m, M.data(), d->qM);
  ServoGains g;
  g.kp.resize(robot.joints());
  g.ki.resize(robot.joints());
  for (int j = 0; j < robot.joints(); ++j) {
    const int dof = robot.dof_adr(j);
    g.kp[j] = M[dof * m->nv + dof] * 2 * kPi * config.bandwidth_hz;
    g.ki[j] = g.kp[j] * 2 * kPi * config.integral_corner_hz;
  }
  return g;
}

VelocityServo::VelocityServo(const ServoGains& gains, const VecJ& tau_max_Nm, double dt_s)
    : VelocityServo(gains, tau_max_Nm, dt_s, VecJ::Ones(tau_max_Nm.size()), VecJ::Zero(tau_max_Nm.size())) {}

VelocityServo::VelocityServo(const ServoGains& gains, const VecJ& tau_max_Nm, double dt_s,
                             const VecJ& reference_scale, const VecJ& reference_offset)
    : gains_(gains), tau_max_(tau_max_Nm), dt_(dt_s), reference_scale_(reference_scale),
      reference_offset_(reference_offset), integral_(VecJ::Zero(tau_max_Nm.size())) {
  const int n = static_cast<int>(tau_max_.size());
  VFSIM_DEMAND(n >= 1 && gains_.kp.size() == n && gains_.ki.size() == n && reference_scale_.size() == n &&
                   reference_offset_.size() == n,
               "one gain, limit, scale and offset per joint");
}

VecJ VelocityServo::Update(const VecJ& qdot_cmd, const VecJ& qdot) {
  const VecJ error = qdot_cmd.cwiseProduct(reference_scale_) + reference_offset_ - qdot;
  VecJ tau(qdot.size());
  for (int j = 0; j < qdot.size(); ++j) {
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
