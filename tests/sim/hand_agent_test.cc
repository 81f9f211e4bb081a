// The scripted hand: intended motion profiles, impedance, imperfections.
#include "sim/hand_agent.h"

#include <gtest/gtest.h>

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
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hand.script[1].speed_mps = -1"), std::string::npos) << e.what();
  }
  HandImperfections p = None();
  p.tremor_hz_min = 12;
  p.tremor_hz_max = 8;
  EXPECT_THROW(HandAgent({}, HandImpedance{}, p, 1, Grip0()), std::invalid_argument);
}

}  // namespace
}  // namespace vfsim
