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
  HandPerception anchored;  // the intention anchored in space (perception: HandPerception tests)
  anchored.threshold_m = anchored.threshold_rad = 0;
  const HandAgent hand({hold}, h, None(), 1, Grip0(), HandEffort{}, anchored);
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

// The agent demands a script it can follow (a scenario's is judged at load,
// with its keys: tests/bad_inputs hand_*); anything else is a caller's bug.
TEST(HandAgent, DemandsAScriptItCanFollow) {
  HandSegment s;
  s.motion = HandMotion::kStroke;
  EXPECT_TRUE(Usable(s));
  s.speed_mps = -1;  // the profile divides by it
  EXPECT_FALSE(Usable(s));
  EXPECT_THROW(HandAgent({HandSegment{}, s}, HandImpedance{}, None(), 1, Grip0()), InvariantError);
  s = HandSegment{};
  s.motion = HandMotion::kRotate;
  s.axis_B = Vec3::Zero();  // normalised
  EXPECT_FALSE(Usable(s));
  HandImperfections p = None();
  p.tremor_hz_min = 12;
  p.tremor_hz_max = 8;  // a uniform draw in [min, max]
  EXPECT_THROW(HandAgent({}, HandImpedance{}, p, 1, Grip0()), InvariantError);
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

// The wrist makes its share of the turn as a couple about the turn's axis:
// the moment about the axis is the same, the force that pulls the grip around
// drops by the share, and so does that pull's moment across the axis (a
// tilted lever's pull tips the tool about the pivot; a turning wrist does not).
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
  // lever at all, and nothing changes. Off the axis it does: a grip taken
  // 45 deg up from the pivot (a tilted pointer), still there while the hand
  // means to have turned it.
  Transform off = Grip0();
  off.p = rot.pivot_B + Vec3(0.15, 0, 0.15);
  const HandAgent c({rot}, HandImpedance{}, None(), 1, off, lever), d({rot}, HandImpedance{}, None(), 1, off, wrist);
  const Vec6 la = c.Wrench(t, off, Vec6::Zero()), lb = d.Wrench(t, off, Vec6::Zero());
  const Vec3 r2 = off.p - rot.pivot_B;
  const Vec3 tangent = Vec3::UnitZ().cross(Vec3(r2.x(), r2.y(), 0)).normalized();
  EXPECT_GT(la.head<3>().dot(tangent), 0.01);
  EXPECT_NEAR(lb.head<3>().dot(tangent), 0.25 * la.head<3>().dot(tangent), 1e-12);
  const Vec3 ma = la.tail<3>() + r2.cross(Vec3(la.head<3>())), mb = lb.tail<3>() + r2.cross(Vec3(lb.head<3>()));
  EXPECT_NEAR(mb.z(), ma.z(), 1e-12);
  // Across the axis: the lever's tangential pull on that grip tips the tool
  // about the pivot as much as it turns it; the wrist's share of that goes.
  const auto across = [](const Vec3& m) { return Vec3(m.x(), m.y(), 0); };
  const Vec3 pull_tip = across(r2.cross(Vec3(la.head<3>().dot(tangent) * tangent)));
  EXPECT_NEAR(pull_tip.norm(), std::abs(r2.cross(Vec3(la.head<3>().dot(tangent) * tangent)).z()), 1e-12);
  EXPECT_LT((across(mb - ma) + 0.75 * pull_tip).norm(), 1e-12);
}

// The bias is a force in N (the forearm's weight on the handle), in the
// stated direction, whatever the push: the push itself is unchanged.
TEST(HandEffort, TheBiasIsASteadyForceInNewtons) {
  HandEffort e;
  e.bias_N = 2.5;
  e.max_force_N = 1e3;  // the cap scales the whole force; here it never binds
  e.bias_direction_B = Vec3(0, 0, -2);  // normalised
  const HandAgent biased({Stroke(0.15, 0.05)}, HandImpedance{}, None(), 1, Grip0(), e);
  HandEffort no_bias = e;
  no_bias.bias_N = 0;
  const HandAgent plain({Stroke(0.15, 0.05)}, HandImpedance{}, None(), 1, Grip0(), no_bias);
  for (double t : {0.0, 2.0, 4.0}) {  // at rest, and the intention 40-odd mm and more out along +y
    const Vec3 push = plain.Wrench(t, Grip0(), Vec6::Zero()).head<3>();
    const Vec3 bias = biased.Wrench(t, Grip0(), Vec6::Zero()).head<3>() - push;
    EXPECT_LT((bias - Vec3(0, 0, -2.5)).norm(), 1e-12) << t;
  }
}

// A hand that lets go makes no wrench at all, with its weight, tremor and
// off-axis wander switched on and the grip far from where it meant it; the
// stroke before it still pushes.
TEST(HandAgent, AReleasedHandMakesNoWrench) {
  HandSegment release;
  release.motion = HandMotion::kRelease;
  release.duration_s = 5;
  HandEffort e;
  e.bias_N = 3;
  HandImperfections wandering;  // tremor and off-axis wander on; no trial variation, so the script's times hold
  wandering.variation = 0;
  const HandAgent hand({Stroke(0.15, 0.05), release}, HandImpedance{}, wandering, 1, Grip0(), e);
  const double stroke_s = ScriptDuration({Stroke(0.15, 0.05)});
  Transform away = Grip0();
  away.p += Vec3(0.02, -0.03, 0.01);
  EXPECT_GT(hand.Wrench(0.5 * stroke_s, away, Vec6::Zero()).norm(), 1);
  for (double t : {stroke_s + 0.01, stroke_s + 2.0, stroke_s + 4.9})
    EXPECT_EQ(hand.Wrench(t, away, Vec6::Constant(0.1)), Vec6::Zero()) << t;
}

// The perception threshold: a grip off the stroke's line by less than it is
// where the hand means it to be (no force across the line); beyond it the
// hand pushes back on the excess only, with its stiffness: the force starts
// from zero at the threshold and grows with the excess, so the tool is
// steered back gently, to the threshold and not past it. Along the stroke the
// intention stays anchored to the script.
TEST(HandPerception, ADeviationBelowTheThresholdGoesUnnoticedBeyondItTheExcessIsSteeredBack) {
  HandPerception p;
  p.threshold_m = 0.010;
  HandImpedance k;
  HandEffort e;
  e.max_force_N = 1e3;
  const HandAgent hand({Stroke(0.15, 0.05)}, k, None(), 1, Grip0(), e, p);
  const double t = 1.0;
  const Vec3 along = hand.Intended(t).p - Grip0().p;  // where the script has the grip by then
  const auto across = [&](double off_m) {
    Transform g = Grip0();
    g.p += along + Vec3(0, 0, -off_m);  // on the script along y, off it below
    return Vec3(hand.Wrench(t, g, Vec6::Zero()).head<3>());
  };
  for (double off : {0.0, 0.004, 0.0099}) {
    EXPECT_LT(std::abs(across(off).z()), 1e-9) << off;
    EXPECT_EQ(across(off).y(), across(0).y()) << "along the stroke: the script's pull (here its damping)";
  }
  EXPECT_NEAR(across(0.012).z(), k.stiffness_N_per_m * 0.002, 1e-9);  // 2 mm beyond: 0.6 N back up
  EXPECT_NEAR(across(0.020).z(), k.stiffness_N_per_m * 0.010, 1e-9);
  // Along the stroke the grip held back at the start is pulled along, as before.
  EXPECT_GT(hand.Wrench(t, Grip0(), Vec6::Zero()).y(), 0.9 * k.stiffness_N_per_m * along.y());
  // Threshold 0: anchored, the old hand: 4 mm off, 1.2 N back.
  HandPerception anchored;
  anchored.threshold_m = 0;
  const HandAgent old({Stroke(0.15, 0.05)}, k, None(), 1, Grip0(), e, anchored);
  Transform g = Grip0();
  g.p += along + Vec3(0, 0, -0.004);
  EXPECT_NEAR(old.Wrench(t, g, Vec6::Zero()).z(), k.stiffness_N_per_m * 0.004, 1e-9);
}

// The same for the grip's orientation about axes other than a rotation's
// own: a tilt of the pointer below the threshold is let be.
TEST(HandPerception, ATiltBelowTheThresholdGoesUnnoticedAboutTheOtherAxes) {
  HandSegment rot;
  rot.motion = HandMotion::kRotate;
  rot.axis_B = Vec3::UnitZ();
  rot.pivot_B = Vec3(0.6, 0.0, 0.30);
  rot.angle_rad = Deg(90);
  rot.angular_speed_radps = 0.3;
  HandPerception p;
  p.threshold_rad = Deg(5);
  HandImpedance k;
  HandEffort e;
  e.max_torque_Nm = 1e3;
  e.wrist_share = 0;
  const HandAgent hand({rot}, k, None(), 1, Grip0(), e, p);
  const double t = 1.0;
  const Transform N = hand.Intended(t);
  const auto tilted = [&](double deg) {
    Transform g = N;
    g.R = Eigen::AngleAxisd(Deg(deg), Vec3::UnitX()).toRotationMatrix() * N.R;
    return Vec3(hand.Wrench(t, g, Vec6::Zero()).tail<3>());
  };
  EXPECT_LT(std::abs(tilted(3).x()), 1e-9);
  EXPECT_LT(std::abs(tilted(3).y()), 1e-9);
  EXPECT_NEAR(-tilted(8).x(), k.rot_stiffness_Nm_per_rad * Deg(3), 1e-6);
}

}  // namespace
}  // namespace vfsim
