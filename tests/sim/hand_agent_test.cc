// The scripted hand: intended motion profiles, impedance, imperfections.
#include "sim/hand_agent.h"

#include <gtest/gtest.h>

#include "controller/parameter_check.h"

#include <stdexcept>

#include "tests/sim/sim_test_support.h"

namespace vfsim {
namespace {

using testing::Deg;

HandImperfections None() {
  HandImperfections p;
  p.off_axis_force_N = p.off_axis_torque_Nm = p.tremor_force_N = p.tremor_torque_Nm = 0;
  p.variation = 0;
  return p;
}

Transform Grip0() {
  Transform T;
  T.p = Vec3(0.6, 0.0, 0.55);
  return T;
}

TEST(HandAgent, StrokeGoesOutByTheAmplitudeAndBackAtThePeakSpeed) {
  HandSegment s;
  s.motion = HandMotion::kStroke;
  s.direction_B = Vec3(0, 2, 0);  // normalised by the agent
  s.amplitude_m = 0.12;
  s.speed_mps = 0.04;
  s.count = 2;
  const HandAgent hand({s}, HandImpedance{}, None(), 1, Grip0());
  // One cycle lasts 2 pi / w with w = 2 v / A.
  const double cycle = 2 * kPi / (2 * 0.04 / 0.12);
  EXPECT_NEAR(hand.duration_s(), 2 * cycle, 1e-12);
  EXPECT_LT((hand.Intended(0).p - Grip0().p).norm(), 1e-15);
  EXPECT_LT((hand.Intended(cycle / 2).p - (Grip0().p + Vec3(0, 0.12, 0))).norm(), 1e-12);
  EXPECT_LT((hand.Intended(cycle).p - Grip0().p).norm(), 1e-12);
  Vec6 twist;
  hand.Intended(cycle / 4, &twist);
  EXPECT_NEAR(twist[1], 0.04, 1e-12);
  // After the script the hand holds where it began.
  EXPECT_LT((hand.Intended(10 * cycle).p - Grip0().p).norm(), 1e-12);
}

TEST(HandAgent, RotationTurnsAboutThePivotAndComesBack) {
  HandSegment s;
  s.motion = HandMotion::kRotate;
  s.axis_B = Vec3::UnitZ();
  s.pivot_B = Vec3(0.6, 0.0, 0.30);  // a TCP below the grip
  s.angle_rad = Deg(360);
  s.angular_speed_radps = 0.6;
  const HandAgent hand({s}, HandImpedance{}, None(), 1, Grip0());
  const double cycle = 2 * kPi / (2 * 0.6 / Deg(360));
  // A quarter of the way: 180 deg turned, the grip still over the pivot's axis.
  const Transform quarter = hand.Intended(cycle / 4);
  EXPECT_NEAR((quarter.p - s.pivot_B).norm(), (Grip0().p - s.pivot_B).norm(), 1e-12);
  const Eigen::AngleAxisd turned(quarter.R * Grip0().R.transpose());
  EXPECT_NEAR(turned.angle(), Deg(180), 1e-9);
  Vec6 twist;
  hand.Intended(cycle / 4, &twist);
  EXPECT_NEAR(twist[5], 0.6, 1e-12);
  // Half way: the full 360 deg, back at the start pose.
  const Transform half = hand.Intended(cycle / 2);
  EXPECT_LT((half.R - Grip0().R).norm(), 1e-9);
}

TEST(HandAgent, ImpedancePullsTheGripToWhereTheHandMeansIt) {
  HandSegment hold;
  hold.duration_s = 1;
  const HandImpedance h;
  const HandAgent hand({hold}, h, None(), 1, Grip0());
  EXPECT_EQ(hand.Wrench(0.5, Grip0(), Vec6::Zero()), Vec6::Zero());
  Transform off = Grip0();
  off.p += Vec3(0.01, 0, 0);
  off.R = Eigen::AngleAxisd(0.1, Vec3::UnitY()).toRotationMatrix();
  const Vec6 w = hand.Wrench(0.5, off, Stack(Vec3(0, 0.1, 0), Vec3::Zero()));
  EXPECT_LT((w.head<3>() - Vec3(-h.stiffness_N_per_m * 0.01, -h.damping_Ns_per_m * 0.1, 0)).norm(), 1e-12);
  EXPECT_LT((w.tail<3>() - Vec3(0, -h.rot_stiffness_Nm_per_rad * 0.1, 0)).norm(), 1e-12);
}

TEST(HandAgent, ImperfectionsAreOffAxisAndTremorIsPhysiological) {
  HandSegment s;
  s.motion = HandMotion::kStroke;
  s.direction_B = Vec3::UnitY();
  s.amplitude_m = 0.1;
  s.speed_mps = 0.05;
  s.count = 3;
  HandImperfections off = None();
  off.off_axis_force_N = 1.0;
  HandImperfections tremor = None();
  tremor.tremor_force_N = 0.3;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const HandAgent a({s}, HandImpedance{}, off, seed, Grip0());
    const HandAgent b({s}, HandImpedance{}, tremor, seed, Grip0());
    int crossings = 0;
    double last = 0, peak = 0;
    for (int i = 0; i <= 10000; ++i) {  // 2 s, grip exactly where intended
      const double t = i * 2e-4;
      Vec6 twist;
      const Transform T = a.Intended(t, &twist);
      const Vec3 f_off = a.Wrench(t, T, twist).head<3>();
      EXPECT_LT(std::abs(f_off.y()), 1e-9) << "off-axis force is perpendicular to the stroke";
      EXPECT_LE(f_off.norm(), 1.0 + 1e-12);
      const Vec3 f_tremor = b.Wrench(t, T, twist).head<3>();
      peak = std::max(peak, f_tremor.norm());
      const double x = f_tremor.x() + f_tremor.y() + f_tremor.z();
      if (i > 0 && (x > 0) != (last > 0)) ++crossings;
      last = x;
    }
    // Two zero crossings per period: 8..12 Hz over 2 s is 32..48 crossings.
    EXPECT_GE(crossings, 31) << "seed " << seed;
    EXPECT_LE(crossings, 49) << "seed " << seed;
    EXPECT_LE(peak, 0.3 + 1e-12);
  }
}

TEST(HandAgent, SameSeedSameHandOtherSeedOtherHand) {
  HandSegment s;
  s.motion = HandMotion::kStroke;
  const HandImperfections p;  // the defaults, variation included
  const HandAgent a({s}, HandImpedance{}, p, 42, Grip0()), b({s}, HandImpedance{}, p, 42, Grip0()),
      c({s}, HandImpedance{}, p, 43, Grip0());
  const Transform T = Grip0();
  EXPECT_EQ(a.Wrench(0.7, T, Vec6::Zero()), b.Wrench(0.7, T, Vec6::Zero()));
  EXPECT_NE(a.Wrench(0.7, T, Vec6::Zero()), c.Wrench(0.7, T, Vec6::Zero()));
  EXPECT_NE(a.duration_s(), c.duration_s()) << "trial-to-trial variation of the stroke";
}

TEST(HandAgent, RefusesBadScriptsNamingTheField) {
  HandSegment s;
  s.motion = HandMotion::kStroke;
  s.speed_mps = -1;
  try {
    HandAgent({HandSegment{}, s}, HandImpedance{}, None(), 1, Grip0());
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), "hand.script[1].stroke.speed_mps");  // the scenario's key
    EXPECT_NE(e.problem().find("-1"), std::string::npos) << e.what();
  }
  HandImperfections p = None();
  p.tremor_hz_min = 12;
  p.tremor_hz_max = 8;
  try {
    HandAgent({}, HandImpedance{}, p, 1, Grip0());
    ADD_FAILURE() << "an inverted tremor band accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), "hand.imperfections.tremor_hz");  // the scenario's key, not the struct's field
  }
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

HandSegment Stroke(double amplitude_m, double speed_mps) {
  HandSegment s;
  s.motion = HandMotion::kStroke;
  s.direction_B = Vec3::UnitY();
  s.amplitude_m = amplitude_m;
  s.speed_mps = speed_mps;
  return s;
}

// A tool held fast (the grip never moves) while the script strokes 150 mm:
// the hand's force stays within its cap, and its clock waits for the tool,
// stopping where the intention leads by max_lead; an open-loop hand would
// pull with 300 N/m x 0.15 m = 45 N.
TEST(HandEffort, AHeldBackToolNeverSeesMoreThanTheCapAndTheIntentionWaits) {
  HandEffort e;
  e.max_force_N = 12;
  e.max_lead_m = 0.06;  // 300 N/m x 60 mm = 18 N: the cap binds first
  HandAgent hand({Stroke(0.15, 0.05)}, HandImpedance{}, None(), 1, Grip0(), e);
  const double dt = 1.0 / 1538;
  double peak = 0;
  for (int n = 0; n < 20 * 1538; ++n) peak = std::max(peak, hand.Step(dt, n * dt, Grip0(), Vec6::Zero()).head<3>().norm());
  EXPECT_LE(peak, 12 + 1e-9);
  EXPECT_GT(peak, 0.9 * 12) << "the cap is what bounds it, not a weak spring";
  // 20 s on, the script's clock has stopped: the intention leads by max_lead.
  const double lead = (hand.IntendedNow().p - Grip0().p).norm();
  EXPECT_NEAR(lead, 0.06, 0.001);
  EXPECT_LT(hand.script_time_s(), 3.0) << "the stroke of 9.4 s waits near its start";
  EXPECT_EQ(hand.WaitRate(hand.IntendedNow()), 1.0) << "a tool that keeps up lets the clock run";
}

// The wrist makes its share of the turn as a couple: the moment about the
// pivot is the same, the force that pulls the grip around drops by the share.
TEST(HandEffort, TheWristTurnsTheToolWithTheSameMomentAndLessPull) {
  HandSegment rot;
  rot.motion = HandMotion::kRotate;
  rot.axis_B = Vec3::UnitZ();
  rot.pivot_B = Vec3(0.6, 0.0, 0.30);
  rot.angle_rad = Deg(90);
  rot.angular_speed_radps = 0.3;
  HandEffort lever, wrist;
  lever.wrist_share = 0;
  wrist.wrist_share = 0.75;
  lever.max_force_N = wrist.max_force_N = 1e3;
  lever.max_torque_Nm = wrist.max_torque_Nm = 1e3;
  const HandAgent a({rot}, HandImpedance{}, None(), 1, Grip0(), lever), b({rot}, HandImpedance{}, None(), 1, Grip0(), wrist);
  // The grip still at its start while the hand means to have turned it.
  const double t = 1.0;
  const Vec6 wa = a.Wrench(t, Grip0(), Vec6::Zero()), wb = b.Wrench(t, Grip0(), Vec6::Zero());
  const Vec3 r = Grip0().p - rot.pivot_B;
  const auto moment_z = [&](const Vec6& w) { return (w.tail<3>() + r.cross(Vec3(w.head<3>()))).z(); };
  EXPECT_GT(moment_z(wa), 0.01);
  EXPECT_NEAR(moment_z(wb), moment_z(wa), 1e-12);
  // The grip is over the pivot's axis here (r is along z): the turn needs no
  // lever at all, and nothing changes. Off the axis it does:
  Transform off = Grip0();
  off.p = rot.pivot_B + Vec3(0.15, 0, 0.15);
  const Vec6 la = a.Wrench(t, off, Vec6::Zero()), lb = b.Wrench(t, off, Vec6::Zero());
  const Vec3 r2 = off.p - rot.pivot_B;
  const Vec3 tangent = Vec3::UnitZ().cross(Vec3(r2.x(), r2.y(), 0)).normalized();
  EXPECT_NEAR(lb.head<3>().dot(tangent), 0.25 * la.head<3>().dot(tangent), 1e-12);
  EXPECT_NEAR((lb.tail<3>() + r2.cross(Vec3(lb.head<3>()))).z(), (la.tail<3>() + r2.cross(Vec3(la.head<3>()))).z(), 1e-12);
}

// The bias is across the push, the stated fraction of it, in the stated direction.
TEST(HandEffort, TheBiasIsAcrossThePushAFractionOfIt) {
  HandEffort e;
  e.bias_fraction = 0.2;
  e.bias_direction_B = Vec3(0, 1, -1);  // made perpendicular to the push
  const HandAgent biased({Stroke(0.15, 0.05)}, HandImpedance{}, None(), 1, Grip0(), e);
  const HandAgent plain({Stroke(0.15, 0.05)}, HandImpedance{}, None(), 1, Grip0());
  const double t = 2.0;  // the intention 40-odd mm out along +y, the grip held at the start
  const Vec3 push = plain.Wrench(t, Grip0(), Vec6::Zero()).head<3>();
  const Vec3 bias = biased.Wrench(t, Grip0(), Vec6::Zero()).head<3>() - push;
  ASSERT_GT(push.norm(), 1.0);
  EXPECT_NEAR(bias.norm(), 0.2 * push.norm(), 1e-9);
  EXPECT_NEAR(bias.dot(push), 0, 1e-9);
  EXPECT_GT(-bias.z(), 0.99 * bias.norm()) << "down, the part of [0, 1, -1] across a push along y";
}

}  // namespace
}  // namespace vfsim
