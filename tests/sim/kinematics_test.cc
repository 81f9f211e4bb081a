// TCP Jacobian, the twist-to-joint-velocity map and inverse kinematics.
#include "sim/kinematics.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "tests/sim/sim_test_support.h"

namespace vfsim {
namespace {

using testing::kPa10Joints;
using testing::Deg;
using testing::ModelPath;
using testing::PaperJoints;
using testing::PaperTarget;

Transform TcpAt(const RobotModel& robot, mjData* d, const VecJ& q) {
  SetJointPositions(robot, q, d);
  mj_kinematics(robot.m(), d);
  mj_comPos(robot.m(), d);
  return TcpTransform(robot, d);
}

// A stated EE->TCP transform (Eq. 9) replaces the tool's: pose and Jacobian follow.
TEST(Kinematics, StatedEeTcpTransformIsUsed) {
  RobotModel robot(ModelPath());
  Transform T_ee_tcp;
  T_ee_tcp.p = Vec3(0.01, -0.02, 0.2);
  T_ee_tcp.R = Eigen::AngleAxisd(0.3, Vec3::UnitX()).toRotationMatrix();
  robot.SetEeTcp(T_ee_tcp);
  DataPtr d = robot.MakeData();
  const VecJ q = PaperJoints();
  const Transform T = TcpAt(robot, d.get(), q);
  const Transform flange = SiteTransform(robot.m(), d.get(), robot.flange_site());
  EXPECT_LT((T.p - (flange.R * T_ee_tcp.p + flange.p)).norm(), 1e-12);
  EXPECT_LT((T.R - flange.R * T_ee_tcp.R).norm(), 1e-12);
  const MatJ J = TcpJacobian(robot, d.get());
  VecJ qp = q;
  qp[3] += 1e-6;
  EXPECT_LT((J.col(3).head<3>() - (TcpAt(robot, d.get(), qp).p - T.p) / 1e-6).norm(), 1e-5);
}

// The Jacobian against central differences of the forward kinematics.
TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const RobotModel robot(ModelPath(), testing::ToolPath("pointer"));
  DataPtr d = robot.MakeData();
  const VecJ q = PaperJoints();
  TcpAt(robot, d.get(), q);
  const MatJ J = TcpJacobian(robot, d.get());
  const double h = 1e-6;
  for (int j = 0; j < kPa10Joints; ++j) {
    VecJ qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    const Transform Tp = TcpAt(robot, d.get(), qp), Tm = TcpAt(robot, d.get(), qm);
    const Vec3 v = (Tp.p - Tm.p) / (2 * h);
    const Eigen::AngleAxisd w(Tp.R * Tm.R.transpose());
    const Vec3 omega = w.axis() * w.angle() / (2 * h);
    EXPECT_LT((J.col(j).head<3>() - v).norm(), 1e-6) << "joint " << j;
    EXPECT_LT((J.col(j).tail<3>() - omega).norm(), 1e-6) << "joint " << j;
  }
}

TEST(Kinematics, InverseKinematicsFindsThePapersConfiguration) {
  const RobotModel robot(ModelPath());
  DataPtr d = robot.MakeData();
  VecJ seed(kPa10Joints);
  seed << 0, Deg(25), Deg(90), 0, Deg(-20), Deg(-80);
  const IkResult ik = SolveIk(robot, PaperTarget(), seed, d.get());
  ASSERT_TRUE(ik.converged);
  EXPECT_LT((ik.q - PaperJoints()).cwiseAbs().maxCoeff(), Deg(0.1)) << ik.q.transpose() / Deg(1);
  const Transform T = TcpAt(robot, d.get(), ik.q);
  EXPECT_LT((T.p - PaperTarget().p).norm(), 1e-9);
  EXPECT_LT((T.R - PaperTarget().R).norm(), 1e-9);
}

// A different seed on the other elbow branch lands on that branch.
TEST(Kinematics, InverseKinematicsStaysOnTheSeedsBranch) {
  const RobotModel robot(ModelPath());
  DataPtr d = robot.MakeData();
  VecJ seed = PaperJoints();
  seed[4] = Deg(25);  // wrist flipped
  seed[3] = Deg(170);
  seed[5] = Deg(90);
  const IkResult ik = SolveIk(robot, PaperTarget(), seed, d.get());
  ASSERT_TRUE(ik.converged);
  EXPECT_GT(ik.q[4], 0) << "kept the flipped wrist";
  EXPECT_LT((TcpAt(robot, d.get(), ik.q).p - PaperTarget().p).norm(), 1e-9);
}

TEST(Kinematics, UnreachableTargetDoesNotConverge) {
  const RobotModel robot(ModelPath());
  DataPtr d = robot.MakeData();
  Transform far = PaperTarget();
  far.p = Vec3(2.0, 0, 0.5);  // beyond the 1.0 m reach from the shoulder
  EXPECT_FALSE(SolveIk(robot, far, PaperJoints(), d.get()).converged);
}

TEST(Kinematics, TwistMapTracksAndRespectsSpeedLimits) {
  const RobotModel robot(ModelPath());
  DataPtr d = robot.MakeData();
  const VecJ q = PaperJoints();
  TcpAt(robot, d.get(), q);
  const MatJ J = TcpJacobian(robot, d.get());
  // A small twist away from singularities is reproduced exactly.
  Vec6 twist;
  twist << 0, 0.05, 0, 0, 0, 0.1;
  const VecJ qdot = TwistToJointVelocity(robot, J, twist, q, DlsConfig{});
  EXPECT_LT((J * qdot - twist).norm(), 1e-9);
  // A huge one is scaled down as a whole: no joint beyond its limit, same direction.
  const VecJ fast = TwistToJointVelocity(robot, J, 100 * twist, q, DlsConfig{});
  EXPECT_LE((fast.cwiseAbs() - robot.qdot_max()).maxCoeff(), 1e-12);
  EXPECT_LT((J * fast).normalized().dot(twist.normalized()), 1 + 1e-12);
  EXPECT_GT((J * fast).normalized().dot(twist.normalized()), 1 - 1e-9);
}

// At a wrist singularity (W1 = 0) the map is the damped least-squares
// solution V diag(s / (s^2 + lambda^2)) U^T x with the adaptive lambda,
// computed here from an independent SVD.
TEST(Kinematics, DampedAtASingularityLikeTheSvdFormula) {
  const RobotModel robot(ModelPath());
  DataPtr d = robot.MakeData();
  VecJ q = PaperJoints();
  q[4] = 0;  // W1 = 0: E2 and W2 aligned
  TcpAt(robot, d.get(), q);
  const MatJ J = TcpJacobian(robot, d.get());
  const DlsConfig c;
  const Eigen::JacobiSVD<MatJ> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec6 s = svd.singularValues();
  ASSERT_LT(s[5], 1e-9) << "singular";
  const double lambda_sq = c.lambda_max * c.lambda_max;  // sigma_min = 0: full damping
  Vec6 gain;
  for (int i = 0; i < 6; ++i) gain[i] = s[i] / (s[i] * s[i] + lambda_sq);
  Vec6 twist;
  twist << 0.01, 0.02, -0.01, 0.05, -0.02, 0.03;
  const VecJ expected = svd.matrixV() * gain.asDiagonal() * (svd.matrixU().transpose() * twist);
  const VecJ qdot = TwistToJointVelocity(robot, J, twist, q, c);
  ASSERT_TRUE(qdot.allFinite());
  EXPECT_LT((qdot - expected).norm(), 1e-3 * expected.norm()) << qdot.transpose() << " vs " << expected.transpose();
}

TEST(Kinematics, JointSlowsDownAtItsLimitAndStops) {
  const RobotModel robot(ModelPath());
  VecJ q = PaperJoints();
  const DlsConfig config;
  // Drive S1 toward +177 deg with joint-space integration of the map.
  const double dt = 1.0 / 200;
  double last_speed = 1e9;
  for (int i = 0; i < 2000; ++i) {
    MatJ J = MatJ::Identity(6, kPa10Joints);  // isolates the limit logic from the arm's geometry
    Vec6 twist = Vec6::Zero();
    twist[0] = 5.0;
    const VecJ qdot = TwistToJointVelocity(robot, J, twist, q, config);
    q += qdot * dt;
    ASSERT_LE(q[0], robot.q_max()[0]) << "passed the limit at step " << i;
    if (robot.q_max()[0] - q[0] < 0.1) {
      EXPECT_LE(qdot[0], last_speed + 1e-12) << "slows down near the limit";
      last_speed = qdot[0];
    }
  }
  EXPECT_NEAR(q[0], robot.q_max()[0] - config.limit_margin_rad, 1e-6);
}

// Near a limit the whole motion slows: the TCP keeps its direction instead of
// being steered by the one joint that is held back.
TEST(Kinematics, AtALimitTheMotionKeepsItsDirection) {
  const RobotModel robot(ModelPath());
  DataPtr d = robot.MakeData();
  VecJ q = PaperJoints();
  q[5] = robot.q_max()[5] - 0.02;  // W2 1.1 deg below its upper limit
  TcpAt(robot, d.get(), q);
  const MatJ J = TcpJacobian(robot, d.get());
  Vec6 twist = Vec6::Zero();
  twist[5] = 0.5;  // turning about base z drives W2 up, into its limit
  const VecJ free = TwistToJointVelocity(robot, J, twist, PaperJoints(), DlsConfig{});
  ASSERT_GT(free[5], 0.5) << "this twist needs W2 to move up fast";
  const VecJ held = TwistToJointVelocity(robot, J, twist, q, DlsConfig{});
  EXPECT_LE(held[5], 10.0 * (0.02 - DlsConfig{}.limit_margin_rad) + 1e-12) << "W2 within its approach bound";
  const Vec6 moved = J * held;
  EXPECT_LT(moved.norm(), twist.norm()) << "slowed down";
  EXPECT_GT(moved.normalized().dot(twist.normalized()), 1 - 1e-9) << "kept its direction";
}

}  // namespace
}  // namespace vfsim
