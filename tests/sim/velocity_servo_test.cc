// The joint-velocity servo on the simulated arm: step response and holding.
#include "sim/velocity_servo.h"

#include <gtest/gtest.h>

#include "sim/kinematics.h"
#include "tests/sim/sim_test_support.h"

namespace vfsim {
namespace {

using testing::kPa10Joints;
using testing::ModelPath;
using testing::PaperJoints;

struct Rig {
  RobotModel robot{ModelPath()};
  DataPtr d = robot.MakeData();
  VelocityServo servo{ServoGainsFromModel(robot, PaperJoints(), ServoConfig{}, d.get()),
                      robot.tau_max(), robot.m()->opt.timestep};
  Rig() {
    mj_resetData(robot.m(), d.get());
    SetJointPositions(robot, PaperJoints(), d.get());
    mj_forward(robot.m(), d.get());
  }
  void Step(const VecJ& qdot_cmd) {
    const VecJ tau = servo.Update(qdot_cmd, JointVelocities(robot, d.get()));
    for (int j = 0; j < kPa10Joints; ++j) d->ctrl[robot.actuator(j)] = tau[j];
    mj_step(robot.m(), d.get());
  }
};

// Requirement (documented in sim/README.md): a 0.2 rad/s step on any joint,
// at the paper's pose under gravity and the published friction, reaches 90 %
// within 50 ms and stays within 5 % from 100 ms on. The other joints feel the
// step through the coupled inertia: an S2 step accelerating at ~33 rad/s^2
// puts M_23 alpha ~ 33 N m on E1 against kp ~ 470 N m s/rad, ~0.07 rad/s. So
// their peak stays under 30 % of the step, and it dies out: under 1 % of the
// step from 100 ms on.
TEST(VelocityServo, TracksAJointVelocityStep) {
  for (int joint = 0; joint < kPa10Joints; ++joint) {
    Rig rig;
    VecJ zero = VecJ::Zero(kPa10Joints);
    for (int i = 0; i < 1538 / 2; ++i) rig.Step(zero);  // settle under gravity first
    VecJ cmd = VecJ::Zero(kPa10Joints);
    cmd[joint] = 0.2;
    double rise_s = -1, worst_late = 0, worst_other = 0, worst_other_late = 0;
    const double dt = rig.robot.m()->opt.timestep;
    for (int i = 1; i <= 1538 / 4; ++i) {  // 0.25 s
      rig.Step(cmd);
      const VecJ qdot = JointVelocities(rig.robot, rig.d.get());
      if (rise_s < 0 && qdot[joint] >= 0.9 * 0.2) rise_s = i * dt;
      if (i * dt >= 0.1) worst_late = std::max(worst_late, std::abs(qdot[joint] - 0.2) / 0.2);
      for (int k = 0; k < kPa10Joints; ++k) {
        if (k == joint) continue;
        worst_other = std::max(worst_other, std::abs(qdot[k]));
        if (i * dt >= 0.1) worst_other_late = std::max(worst_other_late, std::abs(qdot[k]));
      }
    }
    EXPECT_GT(rise_s, 0) << "joint " << joint << " never reached 90 %";
    EXPECT_LT(rise_s, 0.05) << "joint " << joint;
    EXPECT_LT(worst_late, 0.05) << "joint " << joint;
    EXPECT_LT(worst_other, 0.3 * 0.2) << "joint " << joint;
    EXPECT_LT(worst_other_late, 0.01 * 0.2) << "joint " << joint;
    std::printf("joint %s: 90 %% rise %.1f ms, late error %.2f %%, cross-talk peak %.4f, "
                "after 100 ms %.5f rad/s\n",
                RobotNames{}.joints[joint].c_str(), rise_s * 1e3, 100 * worst_late, worst_other,
                worst_other_late);
  }
}

// Zero command holds the arm against gravity: the integrator finds the
// holding torques; the pose creeps while it does, then stops.
TEST(VelocityServo, HoldsThePoseAgainstGravity) {
  Rig rig;
  const VecJ q0 = PaperJoints();
  for (int i = 0; i < 1538; ++i) rig.Step(VecJ::Zero(kPa10Joints));
  const VecJ q1 = JointPositions(rig.robot, rig.d.get());
  for (int i = 0; i < 1538; ++i) rig.Step(VecJ::Zero(kPa10Joints));
  const VecJ q2 = JointPositions(rig.robot, rig.d.get());
  EXPECT_LT((q1 - q0).cwiseAbs().maxCoeff(), 0.01) << "sag while the integrator winds up";
  EXPECT_LT((q2 - q1).cwiseAbs().maxCoeff(), 1e-4) << "no creep once it has";
  std::printf("sag in the first second %.3g rad, creep in the next %.3g rad\n",
              (q1 - q0).cwiseAbs().maxCoeff(), (q2 - q1).cwiseAbs().maxCoeff());
}

TEST(VelocityServo, TorqueIsLimitedAndTheIntegratorDoesNotWindUp) {
  ServoGains g;
  g.kp = VecJ::Constant(kPa10Joints, 10);
  g.ki = VecJ::Constant(kPa10Joints, 100);
  VelocityServo servo(g, VecJ::Constant(kPa10Joints, 5), 0.001);
  VecJ cmd = VecJ::Zero(kPa10Joints);
  cmd[0] = 10;  // asks for 100 N m
  for (int i = 0; i < 1000; ++i) EXPECT_NEAR(servo.Update(cmd, VecJ::Zero(kPa10Joints))[0], 5, 1e-12);
  // On reversal the torque follows at once: nothing was stored while saturated.
  cmd[0] = -0.1;
  EXPECT_NEAR(servo.Update(cmd, VecJ::Zero(kPa10Joints))[0], -1.0 - 100 * 0.1 * 0.001, 1e-9);
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// servo.velocity_offset_radps: told to stand still, each joint creeps at its
// offset (the PI loop tracks the offset reference; gravity and friction are
// fought by the integrator): after the settling, the joints move at the
// offsets given, within 2 %.
TEST(VelocityServo, AnOffsetInTheReferenceMakesTheArmCreepAtIt) {
  Rig rig;
  VecJ offset(kPa10Joints);
  offset << 1e-3, -2e-3, 1.5e-3, -1e-3, 2e-3, -3e-3;
  rig.servo = VelocityServo(ServoGainsFromModel(rig.robot, PaperJoints(), ServoConfig{}, rig.d.get()),
                            rig.robot.tau_max(), rig.robot.m()->opt.timestep, VecJ::Ones(kPa10Joints), offset);
  mj_resetData(rig.robot.m(), rig.d.get());
  SetJointPositions(rig.robot, PaperJoints(), rig.d.get());
  mj_forward(rig.robot.m(), rig.d.get());
  const int steps = 1538;  // 1 s
  VecJ mean_qdot = VecJ::Zero(kPa10Joints);
  for (int i = 0; i < 2 * steps; ++i) {
    rig.Step(VecJ::Zero(kPa10Joints));
    if (i >= steps) mean_qdot += JointVelocities(rig.robot, rig.d.get()) / steps;
  }
  for (int j = 0; j < kPa10Joints; ++j) EXPECT_NEAR(mean_qdot[j], offset[j], 0.02 * std::abs(offset[j])) << j;
}

}  // namespace
}  // namespace vfsim
