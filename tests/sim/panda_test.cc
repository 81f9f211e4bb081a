// The second arm, models/panda.xml (7 joints): its kinematics against an
// independent product of Franka's published modified-DH table, its limits
// against Franka's datasheet, and the redundancy resolution (the null-space
// term moves the joints without moving the TCP).
#include <gtest/gtest.h>

#include <random>

#include "sim/kinematics.h"
#include "sim/robot_model.h"
#include "tests/source_tree.h"

namespace vfsim {
namespace {

RobotNames PandaNames() {
  RobotNames n;
  n.joints = {"joint1", "joint2", "joint3", "joint4", "joint5", "joint6", "joint7"};
  n.actuators = {"actuator1", "actuator2", "actuator3", "actuator4", "actuator5", "actuator6", "actuator7"};
  return n;
}

RobotModel Panda() { return RobotModel(vfsim::testing::SourceTree() + "/models/panda.xml", "", PandaNames()); }

// Franka's table (Craig's convention), joint i: T = Rx(alpha) Tx(a) Rz(q) Tz(d);
// the flange 0.107 m along frame 7's z.
Transform ModifiedDhFlange(const VecJ& q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  Transform T;
  for (int i = 0; i < 7; ++i) {
    Transform step;
    step.R = (Eigen::AngleAxisd(alpha[i], Vec3::UnitX()) * Eigen::AngleAxisd(q[i], Vec3::UnitZ())).toRotationMatrix();
    step.p = Eigen::AngleAxisd(alpha[i], Vec3::UnitX()) * Vec3(a[i], 0, 0) +
             step.R * Vec3(0, 0, d[i]);
    T = T * step;
  }
  Transform flange;
  flange.p = Vec3(0, 0, 0.107);
  return T * flange;
}

TEST(Panda, FlangeMatchesFrankasModifiedDhTable) {
  const RobotModel robot = Panda();
  ASSERT_EQ(robot.joints(), 7);
  DataPtr d = robot.MakeData();
  std::mt19937_64 rng(7);
  for (int n = 0; n < 200; ++n) {
    VecJ q(7);
    for (int j = 0; j < 7; ++j) q[j] = std::uniform_real_distribution<double>(robot.q_min()[j], robot.q_max()[j])(rng);
    SetJointPositions(robot, q, d.get());
    mj_kinematics(robot.m(), d.get());
    const Transform mj = SiteTransform(robot.m(), d.get(), robot.flange_site()), dh = ModifiedDhFlange(q);
    ASSERT_LT((mj.p - dh.p).norm(), 1e-9) << n;
    ASSERT_LT((mj.R - dh.R).norm(), 1e-9) << n;
  }
  // Franka's "ready" pose puts the flange 0.307 m out and 0.590 m up, pointing down.
  VecJ ready(7);
  ready << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4;
  const Transform T = ModifiedDhFlange(ready);
  EXPECT_NEAR(T.p.x(), 0.3069, 1e-4);
  EXPECT_NEAR(T.p.z(), 0.5903, 1e-4);
  EXPECT_NEAR(T.R(2, 2), -1, 1e-12);
}

TEST(Panda, LimitsAreFrankasDatasheet) {
  const RobotModel robot = Panda();
  VecJ q_min(7), q_max(7), qdot(7), tau(7);
  q_min << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973;
  q_max << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973;
  qdot << 2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100;
  tau << 87, 87, 87, 87, 12, 12, 12;
  EXPECT_LT((robot.q_min() - q_min).norm(), 1e-12);
  EXPECT_LT((robot.q_max() - q_max).norm(), 1e-12);
  EXPECT_LT((robot.qdot_max() - qdot).norm(), 1e-12);
  EXPECT_LT((robot.tau_max() - tau).norm(), 1e-12);
  // The sensor carries the same handle as on the PA10.
  EXPECT_NEAR(robot.tool_mass_kg(), 0.35, 1e-12);
}

// A seven-joint arm under a six-D twist: the TCP gets the twist, and the
// null-space term turns the joints toward the middle of their ranges.
TEST(Panda, NullSpaceTermCentresTheJointsWithoutMovingTheTcp) {
  const RobotModel robot = Panda();
  DataPtr d = robot.MakeData();
  VecJ q(7);
  q << 0.6, -0.3, 0.8, -2.2, 0.4, 2.0, 1.2;  // far from the middle in joints 1, 3, 7
  SetJointPositions(robot, q, d.get());
  mj_kinematics(robot.m(), d.get());
  mj_comPos(robot.m(), d.get());
  const MatJ J = TcpJacobian(robot, d.get());
  ASSERT_EQ(J.cols(), 7);
  Vec6 twist;
  twist << 0.02, -0.01, 0.03, 0.05, 0, -0.1;
  DlsConfig off;
  off.null_space_gain_per_s = 0;
  const VecJ with = TwistToJointVelocity(robot, J, twist, q, DlsConfig{});
  const VecJ without = TwistToJointVelocity(robot, J, twist, q, off);
  EXPECT_LT((J * with - twist).norm(), 1e-9);
  EXPECT_LT((J * without - twist).norm(), 1e-9);
  const VecJ self = with - without;  // the self-motion alone
  EXPECT_GT(self.norm(), 1e-3);
  EXPECT_LT((J * self).norm(), 1e-9);
  const VecJ to_middle = 0.5 * (robot.q_min() + robot.q_max()) - q;
  EXPECT_GT(self.dot(to_middle), 0);
  // Standing still with the joints in the middle: nothing moves.
  const VecJ middle = 0.5 * (robot.q_min() + robot.q_max());
  EXPECT_LT(TwistToJointVelocity(robot, J, Vec6::Zero(), middle, DlsConfig{}).norm(), 1e-15);
}

TEST(Panda, AJointTheNamesLeaveOutIsRefused) {
  RobotNames six = PandaNames();
  six.joints.pop_back();
  six.actuators.pop_back();
  try {
    RobotModel(vfsim::testing::SourceTree() + "/models/panda.xml", "", six);
    FAIL() << "loaded";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.names lists 6 joints, the model has 7 degrees of freedom"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vfsim
