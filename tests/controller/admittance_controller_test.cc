// The whole tick: the laws wired together, the exponential decay of Eq. (18)
// against its closed form, saturation, faults and config checks.
#include "controller/admittance_controller.h"

#include <gtest/gtest.h>

#include "controller/parameter_check.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tests/controller/test_support.h"

namespace vfsim {
namespace {

using testing::AxisAngle;
using testing::Deg;

Vec6 V6(double a, double b, double c, double d, double e, double f) {
  return (Vec6() << a, b, c, d, e, f).finished();
}

VirtualFixture LineAlongBaseY() {
  return VirtualFixture({{UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 1, 0), "l1"}});
}

ControllerConfig Config(CompensationMode mode) {
  ControllerConfig c;
  c.mode = mode;
  c.gains = AdmittanceGains::LinearAngular(0.005, 0.05, 0.0);
  c.k_d = 0.9;
  c.k_V_per_s = 5.0;
  c.limits = TwistLimits{10.0, 10.0};  // out of the way unless a test wants them
  c.deadband = Deadband{};             // likewise; it has tests of its own
  return c;
}

// Sec. 5.1's target: p = [621, 0, 548] mm, rpy = [-90, 0, -90] deg as Rz Ry Rx.
Pose PaperTarget() {
  const Quat q = AxisAngle(Vec3(0, 0, 1), Deg(-90)) * AxisAngle(Vec3(1, 0, 0), Deg(-90));
  return Pose{Vec3(0.621, 0, 0.548), q};
}

// The twist in C as seen in the base: v_B = R v_C, omega_B = R omega_C.
Vec6 ToBase(const Pose& pose, const Vec6& twist_C) {
  return (Vec6() << pose.q_B * Vec3(twist_C.head<3>()), pose.q_B * Vec3(twist_C.tail<3>())).finished();
}

// Moves a pose by a base-frame twist held for dt.
Pose Advance(const Pose& pose, const Vec6& twist_B, double dt) {
  Pose next = pose;
  next.p_B += twist_B.head<3>() * dt;
  const Vec3 w = twist_B.tail<3>() * dt;
  if (w.norm() > 0) next.q_B = (AxisAngle(w, w.norm()) * pose.q_B).normalized();
  return next;
}

// Eq. (18) with no force: the error in V decays as exp(-k_V t), position and
// orientation alike. Integrated with Heun's method on the pose, 1 ms steps.
TEST(AdmittanceController, AutonomousCompensationDecaysAsExpMinusKvT) {
  const Pose target = PaperTarget();
  AdmittanceController ctrl(LineAlongBaseY(), Config(CompensationMode::kAutonomous));
  // Start 6 mm off in z, 4 mm along the line (not an error), 3 deg off in attitude.
  Pose tcp{target.p_B + Vec3(0, 0.004, 0.006),
           target.q_B * AxisAngle(Vec3(1, 2, -1), Deg(3))};
  const TickOutput first = ctrl.Tick({tcp, target, Vec6::Zero()});
  const double pos0 = first.error.pos_m, ori0 = first.error.ori_rad;
  ASSERT_NEAR(pos0, 0.006, 1e-12);
  ASSERT_NEAR(ori0, Deg(3), 1e-12);

  const double k_V = 5.0, dt = 1e-3;
  for (int step = 1; step <= 1000; ++step) {
    const Vec6 v1 = ToBase(tcp, ctrl.Tick({tcp, target, Vec6::Zero()}).twist_cmd_C);
    const Pose predicted = Advance(tcp, v1, dt);
    const Vec6 v2 = ToBase(predicted, ctrl.Tick({predicted, target, Vec6::Zero()}).twist_cmd_C);
    tcp = Advance(tcp, 0.5 * (v1 + v2), dt);
    if (step % 100 == 0) {
      const double t = step * dt;
      const TickOutput now = ctrl.Tick({tcp, target, Vec6::Zero()});
      EXPECT_NEAR(now.error.pos_m / pos0, std::exp(-k_V * t), 1e-5) << "t = " << t;
      EXPECT_NEAR(now.error.ori_rad / ori0, std::exp(-k_V * t), 1e-5) << "t = " << t;
    }
  }
  // The along-line offset is not an error and is left alone.
  EXPECT_NEAR(tcp.p_B.y() - target.p_B.y(), 0.004, 1e-9);
}

// Without compensation the same start never improves: Eq. (6) with no force
// commands nothing.
// Eq. (13) read literally (fixture.error_angle: half): the TCP tilted 4 deg
// off the target about x and 3 mm off the line measures |e_r| = 2 deg, its
// e_V's angular part half the full reading's, the position untouched, and
// Eq. (18)'s k_V e_V turns it back at half the rate.
TEST(EvaluateFixture, TheHalfAngleReadingOfEq13MeasuresHalfTheRotation) {
  VirtualFixture full = LineAlongBaseY(), half = LineAlongBaseY();
  half.set_error_angle(ErrorAngle::kHalf);
  const Pose target = PaperTarget();
  Pose tcp = target;
  tcp.p_B += Vec3(0, 0, 0.003);
  tcp.q_B = AxisAngle(Vec3(1, 0, 0), Deg(4)) * target.q_B;
  ProjectionPair P;
  DeviationError ef, eh;
  ASSERT_TRUE(EvaluateFixture(full, tcp, target, &P, &ef));
  ASSERT_TRUE(EvaluateFixture(half, tcp, target, &P, &eh));
  EXPECT_NEAR(ef.ori_rad, Deg(4), 1e-12);
  EXPECT_NEAR(eh.ori_rad, Deg(2), 1e-12);
  EXPECT_LT((eh.e_V_C.tail<3>() - 0.5 * ef.e_V_C.tail<3>()).norm(), 1e-15);
  EXPECT_EQ(eh.e_V_C.head<3>(), ef.e_V_C.head<3>());
  EXPECT_NEAR(eh.pos_m, 0.003, 1e-12);
  AdmittanceController a(full, Config(CompensationMode::kAutonomous)), b(half, Config(CompensationMode::kAutonomous));
  const TickOutput oa = a.Tick({tcp, target, Vec6::Zero(), 0}), ob = b.Tick({tcp, target, Vec6::Zero(), 0});
  EXPECT_LT((ob.twist_cmd_C.tail<3>() - 0.5 * oa.twist_cmd_C.tail<3>()).norm(), 1e-15);
}

TEST(AdmittanceController, NoCompensationAndNoForceHoldsStill) {
  const Pose target = PaperTarget();
  AdmittanceController ctrl(LineAlongBaseY(), Config(CompensationMode::kNone));
  const Pose tcp{target.p_B + Vec3(0, 0, 0.006), target.q_B};
  const TickOutput out = ctrl.Tick({tcp, target, Vec6::Zero()});
  EXPECT_EQ(out.law, ActiveLaw::kNone);
  EXPECT_EQ(out.twist_cmd_C, Vec6::Zero());
  EXPECT_NEAR(out.error.pos_m, 0.006, 1e-12);
}

// The fixture is in the base frame; the wrench and twist are in C. On the
// paper's target (rpy -90, 0, -90 as Rz Ry Rx) the TCP's axes are x = -y_B,
// y = -z_B, z = +x_B, worked by hand: the line along base y is C's x axis, so
// only the x_C part of a push moves the TCP.
TEST(AdmittanceController, GuidanceWorksInTheControlFrame) {
  const Pose target = PaperTarget();
  ASSERT_LT((target.q_B * Vec3(1, 0, 0) - Vec3(0, -1, 0)).norm(), 1e-12);
  ASSERT_LT((target.q_B * Vec3(0, 1, 0) - Vec3(0, 0, -1)).norm(), 1e-12);
  ASSERT_LT((target.q_B * Vec3(0, 0, 1) - Vec3(1, 0, 0)).norm(), 1e-12);
  AdmittanceController ctrl(LineAlongBaseY(), Config(CompensationMode::kNone));
  const TickOutput out = ctrl.Tick({target, target, V6(3, -2, 4, 0.5, 0.2, 0.1)});
  EXPECT_LT((out.twist_cmd_C - V6(0.005 * 3, 0, 0, 0, 0, 0)).norm(), 1e-15);
}

TEST(AdmittanceController, ManualModeFiltersAndReportsGammaE) {
  const Pose target{Vec3::Zero(), Quat::Identity()};
  AdmittanceController ctrl(LineAlongBaseY(), Config(CompensationMode::kManual));
  const Pose below{Vec3(0, 0, -0.01), Quat::Identity()};  // e_V points +z
  const TickOutput out = ctrl.Tick({below, target, V6(0, 5, -3, 0, 0, 0)});
  EXPECT_EQ(out.law, ActiveLaw::kManual);
  EXPECT_EQ(out.gamma_e_C, V6(0, 5, 0, 0, 0, 0));
  EXPECT_GT(out.twist_cmd_C[2], 0);
}

TEST(AdmittanceController, CombinedModeSwitchesOnTheError) {
  const Pose target{Vec3::Zero(), Quat::Identity()};
  ControllerConfig c = Config(CompensationMode::kCombined);
  c.thresholds.pos_manual_m = 2e-3;
  c.thresholds.pos_autonomous_m = 1e-3;
  AdmittanceController ctrl(LineAlongBaseY(), c);
  const auto at_z = [&](double z) {
    return ctrl.Tick({Pose{Vec3(0, 0, z), Quat::Identity()}, target, Vec6::Zero()});
  };
  TickOutput out = at_z(0.005);
  EXPECT_EQ(out.law, ActiveLaw::kManual);
  EXPECT_EQ(out.twist_cmd_C, Vec6::Zero()) << "far off and no force: the robot waits (Sec. 6)";
  out = at_z(0.0005);
  EXPECT_EQ(out.law, ActiveLaw::kAutonomous);
  EXPECT_NEAR(out.twist_cmd_C[2], -5.0 * 0.0005, 1e-15);
  EXPECT_EQ(at_z(0.0015).law, ActiveLaw::kAutonomous);
  EXPECT_EQ(at_z(0.0025).law, ActiveLaw::kManual);
  ctrl.Reset();
  EXPECT_EQ(at_z(0.0015).law, ActiveLaw::kManual);
}

TEST(SaturateTwist, ScalesTheWholeTwistKeepingItsDirection) {
  const TwistLimits limits{0.1, 0.5};
  bool saturated = true;
  EXPECT_EQ(SaturateTwist(V6(0.06, 0.08, 0, 0.3, 0, 0), limits, &saturated),
            V6(0.06, 0.08, 0, 0.3, 0, 0));
  EXPECT_FALSE(saturated);
  // |v| = 0.2: halve everything.
  Vec6 out = SaturateTwist(V6(0.12, 0.16, 0, 0.4, 0, 0), limits, &saturated);
  EXPECT_TRUE(saturated);
  EXPECT_LT((out - V6(0.06, 0.08, 0, 0.2, 0, 0)).norm(), 1e-15);
  // |omega| = 2 is the tighter limit: scale by 0.25.
  out = SaturateTwist(V6(0.2, 0, 0, 0, 2, 0), limits, &saturated);
  EXPECT_LT((out - V6(0.05, 0, 0, 0, 0.5, 0)).norm(), 1e-15);
}

TEST(AdmittanceController, SaturatesTheCommandButLogsTheLawsTwist) {
  ControllerConfig c = Config(CompensationMode::kNone);
  c.gains = AdmittanceGains::Scalar(0.01, 1.0);
  c.limits = TwistLimits{0.1, 0.5};
  AdmittanceController ctrl(VirtualFixture({}), c);
  const Pose at{Vec3::Zero(), Quat::Identity()};
  const TickOutput out = ctrl.Tick({at, at, V6(0, 0, 50, 0, 0, 0)});  // 0.5 m/s asked
  EXPECT_TRUE(out.saturated);
  EXPECT_NEAR(out.twist_law_C[2], 0.5, 1e-15);
  EXPECT_NEAR(out.twist_cmd_C[2], 0.1, 1e-15);
}

TEST(AdmittanceController, NonFiniteInputGivesZeroTwistAndAFault) {
  AdmittanceController ctrl(LineAlongBaseY(), Config(CompensationMode::kAutonomous));
  const Pose target{Vec3::Zero(), Quat::Identity()};
  const Pose off{Vec3(0, 0, 0.01), Quat::Identity()};
  TickOutput out = ctrl.Tick({off, target, V6(0, NAN, 0, 0, 0, 0)});
  EXPECT_EQ(out.twist_cmd_C, Vec6::Zero());
  EXPECT_TRUE(out.faults & kFaultNonFiniteInput);
  Pose bad = off;
  bad.p_B.x() = INFINITY;
  out = ctrl.Tick({bad, target, Vec6::Zero()});
  EXPECT_TRUE(out.faults & kFaultNonFiniteInput);
  EXPECT_EQ(out.twist_cmd_C, Vec6::Zero());
  bad = off;
  bad.q_B = Quat(0, 0, 0, 0);
  out = ctrl.Tick({bad, target, Vec6::Zero()});
  EXPECT_TRUE(out.faults & kFaultBadQuaternion);
  EXPECT_EQ(out.twist_cmd_C, Vec6::Zero());
  // A finite tick after a fault works again: the run, not the law, latches.
  out = ctrl.Tick({off, target, Vec6::Zero()});
  EXPECT_EQ(out.faults, kFaultNone);
  EXPECT_NEAR(out.twist_cmd_C[2], -0.05, 1e-15);
}

TEST(AdmittanceController, DependentMixedFrameUnitsFaultTheTick) {
  const VirtualFixture fixture({{UnitKind::kLinear, UnitFrame::kBase, Vec3(1, 0, 0), ""},
                                {UnitKind::kLinear, UnitFrame::kTcp, Vec3(0, 1, 0), ""}});
  AdmittanceController ctrl(fixture, Config(CompensationMode::kNone));
  const Pose target{Vec3::Zero(), Quat::Identity()};
  const Pose turned{Vec3::Zero(), AxisAngle(Vec3(0, 0, 1), Deg(90))};
  const TickOutput out = ctrl.Tick({turned, target, V6(1, 1, 1, 0, 0, 0)});
  EXPECT_TRUE(out.faults & kFaultDegenerateFixture);
  EXPECT_EQ(out.twist_cmd_C, Vec6::Zero());
}

// The laws judge no user input (the scenario loader does, by the schema's
// bounds): they demand what their arithmetic needs, and a configuration
// without it is a caller's bug, an InvariantError naming the condition.
TEST(AdmittanceController, DemandsOnlyWhatItsArithmeticNeeds) {
  const auto broken = [](const ControllerConfig& c) {
    try {
      AdmittanceController ctrl(VirtualFixture({}), c);
    } catch (const InvariantError& e) {
      EXPECT_NE(std::string(e.what()).find("invariant broken: Usable(config_)"), std::string::npos) << e.what();
      return true;
    }
    return false;
  };
  EXPECT_FALSE(broken(Config(CompensationMode::kManual)));
  ControllerConfig c = Config(CompensationMode::kManual);
  c.gains.c_U[0] = -0.1;
  EXPECT_TRUE(broken(c));
  c = Config(CompensationMode::kAutonomous);
  c.k_V_per_s = NAN;
  EXPECT_TRUE(broken(c));
  c = Config(CompensationMode::kNone);
  c.limits.angular_radps = 0;  // the limits divide
  EXPECT_TRUE(broken(c));
  c = Config(CompensationMode::kManual);
  c.k_d = 1.5;
  EXPECT_TRUE(broken(c));
  // Beyond the scenario's bounds but within the arithmetic's: the schema's
  // c_V <= 1 and k_V <= 1000 are the only bounds a user meets.
  c = Config(CompensationMode::kManual);
  c.gains.c_V[4] = 1.2;
  c.k_V_per_s = 5000;
  EXPECT_TRUE(Usable(c));
  EXPECT_FALSE(broken(c));
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// Eq. (15) in millimetres: the error term weighs 1000x more in D_e. The TCP
// 1 mm below the line, a 5 N push along it: D_e = (1 - k_d) P_U gamma +
// k_d |gamma| e_V tilts by atan(k_d e / (1 - k_d)) toward the line: 0.009 (m)
// against 9 (mm), so the twist toward the line is 5 N * c_U * sin cos of it.
TEST(AdmittanceController, Eq15InMillimetresWeighsTheErrorAThousandTimesMore) {
  const Pose target{Vec3::Zero(), Quat::Identity()};
  const Pose below{Vec3(0, 0, -0.001), Quat::Identity()};
  const auto toward_line = [&](ManualErrorUnits units) {
    ControllerConfig c = Config(CompensationMode::kManual);
    c.manual_error_units = units;
    AdmittanceController ctrl(LineAlongBaseY(), c);
    return ctrl.Tick({below, target, V6(0, 5, 0, 0, 0, 0)}).twist_cmd_C[2];
  };
  const auto expected = [](double e) {  // k_d = 0.9, |gamma| = 5, c_U = 0.005
    const double tilt = std::atan2(0.9 * 5 * e, 0.1 * 5);
    return 0.005 * 5 * std::cos(tilt) * std::sin(tilt);
  };
  EXPECT_NEAR(toward_line(ManualErrorUnits::kSi), expected(0.001), 1e-12);
  EXPECT_NEAR(toward_line(ManualErrorUnits::kMmRad), expected(1.0), 1e-12);
  EXPECT_NEAR(toward_line(ManualErrorUnits::kMmDeg), expected(1.0), 1e-12) << "no angular error here";
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// Compensation keeps priority under the limits: k_V e_V passes whole, the
// hand's part yields first, its direction kept.
TEST(SaturateTwist, TheCompensationKeepsPriorityAndTheHandYieldsKeepingItsDirection) {
  const TwistLimits L{0.1, 0.5};
  bool sat = false;
  // The hand asks 2 rad/s, the compensation 0.02 m/s (a fifth of its limit):
  // the hand gets four fifths of the angular limit.
  const Vec6 hand = V6(0, 0, 0, 0, 2.0, 0), comp = V6(0.02, 0, 0, 0, 0, 0);
  const Vec6 out = SaturateTwist(hand, comp, L, &sat);
  EXPECT_TRUE(sat);
  EXPECT_EQ(out.head<3>(), comp.head<3>()) << "the compensation whole";
  EXPECT_NEAR(out.tail<3>().norm(), 0.4, 1e-12) << "the hand in what the compensation leaves";
  EXPECT_LT(out.tail<3>().normalized().cross(Vec3::UnitY()).norm(), 1e-12) << "in its own direction";
  // A hand's part the size of the limits, and a compensation that takes half
  // of the linear limit: the hand keeps half of its part.
  const Vec6 h2 = V6(0, 0.1, 0, 0, 0, 0.5);
  const Vec6 out2 = SaturateTwist(h2, V6(0.05, 0, 0, 0, 0, 0), L, &sat);
  EXPECT_LT((out2 - V6(0.05, 0.05, 0, 0, 0, 0.25)).norm(), 1e-12);
  // A compensation beyond a limit alone: scaled into it, the hand stopped.
  const Vec6 out3 = SaturateTwist(V6(0, 0.05, 0, 0, 0, 0), V6(0.3, 0, 0, 0, 0, 0), L, &sat);
  EXPECT_LT((out3 - V6(0.1, 0, 0, 0, 0, 0)).norm(), 1e-12);
  // No compensation: exactly the plain saturation.
  bool sat_plain = false;
  const Vec6 big = V6(0.3, -0.2, 0.1, 0.4, 0.9, -0.2);
  EXPECT_LT((SaturateTwist(big, Vec6::Zero(), L, &sat) - SaturateTwist(big, L, &sat_plain)).norm(), 1e-12);
  EXPECT_EQ(sat, sat_plain);
  // Within the limits nothing changes.
  const Vec6 small = V6(0.01, 0, 0, 0, 0.1, 0);
  EXPECT_EQ(SaturateTwist(small, V6(0.001, 0, 0, 0, 0, 0), L, &sat), small + V6(0.001, 0, 0, 0, 0, 0));
  EXPECT_FALSE(sat);
}

}  // namespace
}  // namespace vfsim
