// The new fixtures in the closed loop, on their example scenarios
// (scenarios/examples/): what the geometry promises, measured on the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "sim/ring_monitor.h"
#include "tests/source_tree.h"
#include "tools/experiment/experiment.h"

namespace vfsim {
namespace {

struct Ticks : TickSink {
  std::vector<TickRecord> all;
  void OnTick(const TickRecord& r) override { all.push_back(r); }
};

RunResult RunExample(const std::string& name, Ticks* ticks, const std::vector<std::string>& sets = {}) {
  const Scenario s = LoadScenario(vfsim::testing::SourceTree() + "/scenarios/examples/" + name + ".yaml", "", sets);
  ClosedLoop loop = MakeClosedLoop(s, *LoadRobot(s));
  return loop.Run(s.duration_s, ticks);
}

// The L of path.yaml: 100 mm along y from (621, -50, 548) mm, then 60 mm up,
// the corner blended over 10 mm each side.
TEST(PathFixture, TheToolFollowsTheLAroundItsCorner) {
  Ticks t;
  const RunResult r = RunExample("path", &t);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
  double z_max = 0, y_max = -1, worst_legs = 0, worst_corner = 0, sum = 0;
  for (const TickRecord& k : t.all) {
    const Vec3 p = k.tcp_B.p_B - Vec3(0.621, 0, 0.548);
    z_max = std::max(z_max, p.z());
    y_max = std::max(y_max, p.y());
    // Its distance to the corner (0.05, 0).
    const double from_corner = std::hypot(p.y() - 0.05, p.z());
    if (from_corner < 0.015) worst_corner = std::max(worst_corner, k.control.error.pos_m);
    if (from_corner > 0.040) worst_legs = std::max(worst_legs, k.control.error.pos_m);
    if (from_corner > 0.015) {
      // Outside the blend the error is the distance to the L (independently:
      // to each leg as a segment: y in [-0.05, 0.05] at z = 0, z in [0, 0.06] at y = 0.05).
      const double to_first = (p - Vec3(0, std::clamp(p.y(), -0.05, 0.05), 0)).norm();
      const double to_second = (p - Vec3(0, 0.05, std::clamp(p.z(), 0.0, 0.06))).norm();
      EXPECT_NEAR(k.control.error.pos_m, std::min(to_first, to_second), 1e-12) << "t " << k.t_s;
    }
    sum += k.control.error.pos_m;
  }
  EXPECT_GT(y_max, 0.048) << "reached the corner";
  EXPECT_GT(z_max, 0.04) << "went up the second leg";
  EXPECT_LT(z_max, 0.060 + 0.002) << "stopped at the end (within a soft end's give)";
  // At the corner the blended tangent cuts it, never deeper than the chord
  // between the blend's ends, 10 mm / sqrt(2) from the corner. After it the
  // error dies away at autonomous compensation's rate (1 / k_V = 0.2 s, 6 mm
  // of travel at 30 mm/s): 40 mm on, and on the first leg, the tool is on the
  // line within the servo's lag.
  EXPECT_LT(worst_legs, 0.1e-3);
  EXPECT_LT(worst_corner, 0.010 / std::sqrt(2));
  EXPECT_LT(sum / t.all.size(), 0.2e-3);
}

// The summary states a path fixture's D at the start: the first leg's
// direction (base y), then no angular column (no rotation allowed).
TEST(PathFixture, TheSummaryStatesThePathsTangentAtTheStartInD) {
  const Scenario s = LoadScenario(vfsim::testing::SourceTree() + "/scenarios/examples/path.yaml", "", {"duration_s=0.05"});
  const std::string dir = ::testing::TempDir() + "/vfsim_fixture_test_D";
  const RunOutcome o = RunScenario(s, *LoadRobot(s), dir, nullptr);
  ASSERT_EQ(o.result.status, RunStatus::kCompleted);
  std::ifstream in(dir + "/summary.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string D = text.substr(text.find("\"D_base\""), 200);
  // Six rows of one column: [0], [1], [0], [0], [0], [0] (up to rounding).
  int rows = 0;
  double col[6];
  for (std::size_t at = D.find('['); rows < 6; ++rows) {
    at = D.find('[', at + 1);
    col[rows] = std::strtod(D.c_str() + at + 1, nullptr);
  }
  const double expected[6] = {0, 1, 0, 0, 0, 0};
  for (int r = 0; r < 6; ++r) EXPECT_NEAR(col[r], expected[r], 1e-12) << "row " << r << " of " << D;
}

// boundary.yaml: a wall 20 mm along +y from the start, the hand pushing
// into it with 15 N and then sliding up along it.
TEST(BoundaryFixture, AHandPushingIntoAWallNeverTakesTheToolPastItByMoreThanTheServosLag) {
  Ticks t;
  const RunResult r = RunExample("boundary", &t);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
  const double wall_y = 0.020;
  double y_max = -1, z_min = 1, z_max = -1;
  for (const TickRecord& k : t.all) {
    const Vec3 p = k.tcp_B.p_B - Vec3(0.621, 0, 0.548);
    y_max = std::max(y_max, p.y());
    if (k.t_s > 3.3) z_min = std::min(z_min, p.z()), z_max = std::max(z_max, p.z());
  }
  // The servo's lag: the tool moves at most ~20 mm/s here; in one 5 ms tick
  // that is 0.1 mm. It stops within that of the wall, having reached it.
  EXPECT_LT(y_max - wall_y, 0.1e-3);
  EXPECT_GT(y_max, wall_y - 0.5e-3);
  // Along the wall it moves freely: the 10 N upward push carries it > 20 mm.
  EXPECT_GT(z_max - z_min, 0.020);
}

// remote_centre.yaml: the pointer's tip held at a point while the hand turns
// the tool at 45 deg/s (c_U_angular 0.5, the sensor's 20 Hz low-pass on). The
// tip stays within the servo's lag: the flange, |T_ee_tcp| from the tip,
// swings at w |T_ee_tcp|, and a tick (5 ms) plus the velocity loop's time
// constant (1 / (2 pi 50 Hz)) of that is how far the tip can drift before
// the compensation acts.
TEST(RemoteCentre, TheTipStaysOnThePivotWithinTheServosLagWhileTheHandTurnsTheTool) {
  const Scenario s = LoadScenario(vfsim::testing::SourceTree() + "/scenarios/examples/remote_centre.yaml", "", {});
  Ticks t;
  ClosedLoop loop = MakeClosedLoop(s, *LoadRobot(s));
  const RunResult r = loop.Run(s.duration_s, &t);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
  const double lever_m = LoadRobot(s)->T_ee_tcp().p.norm();
  const double lag_m = 45 * kPi / 180 * lever_m * (1.0 / 200 + 1 / (2 * kPi * 50));
  double worst = 0;
  for (const TickRecord& k : t.all) worst = std::max(worst, k.control.error.pos_m);
  EXPECT_LT(worst, lag_m) << "lever " << lever_m << " m";
  EXPECT_EQ(r.safety.fixture_violation.count, 0);
}

// The same case with the raw sensor: the wrist sensor feels the tool's inertia
// I about the tip (~0.012 kg m^2), so the angular admittance loop
// w_k+1 = c (tau_hand - I (w_k - w_k-1) / T) has the characteristic
// z^2 + a z - a with a = c I / T: stable for a < 0.5, i.e. c_U_angular below
// ~0.2 at 200 Hz (the servo's smoothing moves the onset to 0.26..0.28, see
// scenarios/README.md). At 0.1 it holds within the lag; at 0.5 it oscillates
// near the tick's Nyquist frequency (the root near z = -1), and the run must
// say so: the ring diagnostic names it, never a clean run. The paper's
// processing (the tick's mean and the 20 Hz low-pass) holds it at 0.5.
TEST(RemoteCentre, WithoutTheSensorFilterTheAdmittanceLoopIsStableOnlyBelowItsInertiaBound) {
  const auto worst_of = [](const Ticks& t) {
    double worst = 0;
    for (const TickRecord& k : t.all) worst = std::max(worst, k.control.error.pos_m);
    return worst;
  };
  Ticks low;
  const RunResult held = RunExample("remote_centre", &low, {"sensor.lowpass_hz=0", "control.c_U_angular=0.1"});
  ASSERT_EQ(held.status, RunStatus::kCompleted) << held.fault_detail;
  EXPECT_LT(worst_of(low), 1e-3);  // the filtered case's lag bound is ~1.1 mm
  EXPECT_EQ(held.safety.fixture_violation.count, 0);
  EXPECT_FALSE(held.safety.ring.rings);

  Ticks high;
  const RunResult swung = RunExample("remote_centre", &high, {"sensor.lowpass_hz=0", "control.c_U_angular=0.5"});
  ASSERT_EQ(swung.status, RunStatus::kCompleted) << swung.fault_detail;
  EXPECT_GT(worst_of(high), 5e-3);
  EXPECT_TRUE(swung.safety.ring.rings);
  // Sustained, not a transient of the start: the run's last half, on its own,
  // rings too. (Not every window does: the hand's demand drives the swinging
  // command into the twist limit, and a window or two of the clipped swing
  // reads quiet; 14 of 16 here.)
  const Scenario rc = LoadScenario(vfsim::testing::SourceTree() + "/scenarios/examples/remote_centre.yaml", "", {});
  RingMonitor last_half(RingLimits{}, rc.loop.control_rate_hz);
  for (const TickRecord& k : high.all)
    if (k.t_s >= rc.duration_s / 2) last_half.Add(k.twist_cmd_B);
  EXPECT_TRUE(last_half.Record().rings) << last_half.Record().ringing_windows << " of "
                                        << last_half.Record().windows << " windows";
  EXPECT_GT(swung.safety.ring.hf_rms_angular_radps, 10 * RingLimits{}.angular_radps);
  EXPECT_GT(swung.safety.ring.frequency_hz, 60) << "the root near z = -1: towards the 100 Hz Nyquist";

  // Filtered as the paper's software filters, at the same admittance: no ring.
  Ticks filtered;
  const RunResult kept = RunExample("remote_centre", &filtered,
                                    {"sensor.mean_over_tick=true", "sensor.lowpass_hz=20", "control.c_U_angular=0.5"});
  ASSERT_EQ(kept.status, RunStatus::kCompleted) << kept.fault_detail;
  EXPECT_FALSE(kept.safety.ring.rings);
  EXPECT_EQ(kept.safety.ring.ringing_windows, 0);
  EXPECT_LT(worst_of(filtered), 1e-3);
}

// moving_pivot.yaml: the pivot moves 5 mm sin(2 pi t / 4 s) along z; no hand.
// Autonomous compensation is a first-order tracker at k_V = 5/s: the TCP
// follows x_m through k / (s + k), so against the true target the error is
// |1 - e^{-i w tau} k / (i w + k)| A, tau the measurement's delay.
double PredictedLag(double tau_s, double A = 5e-3, double period_s = 4) {
  const double w = 2 * kPi / period_s, k = 5;
  const std::complex<double> H = k / std::complex<double>(k, w), delay = std::exp(std::complex<double>(0, -w * tau_s));
  return A * std::abs(1.0 - H * delay);
}

// The largest true-target error after the tracker's transient (2 s = 10 / k_V).
double SteadyMaxError(const std::vector<std::string>& sets, const std::string& example = "moving_pivot") {
  Ticks t;
  const RunResult r = RunExample(example, &t, sets);
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
  double worst = 0;
  for (const TickRecord& k : t.all)
    if (k.t_s > 2) worst = std::max(worst, k.error_true.pos_m);
  return worst;
}

TEST(MovingTarget, AutonomousCompensationTracksABreathingPivotWithTheLagOfAFirstOrderTracker) {
  // Measured exactly: tau = 0, A w / sqrt(w^2 + k^2) = 1.50 mm; the servo adds a little.
  const double exact = SteadyMaxError({"target.motion.nav_rate_hz=0"});
  EXPECT_NEAR(exact, PredictedLag(0), 0.05 * PredictedLag(0));
  // At 60 Hz, 20 ms late: on average 20 ms + half a sample (8.3 ms) behind,
  // 1.71 mm; the 0.05 mm noise adds its few tenths of a sigma.
  const double navigated = SteadyMaxError({});
  EXPECT_NEAR(navigated, PredictedLag(0.02 + 0.5 / 60), 0.06 * PredictedLag(0.02 + 0.5 / 60));
  EXPECT_GT(navigated, exact);
  // A still target is held exactly (the motion is what the error is made of).
  EXPECT_LT(SteadyMaxError({"target.motion.amplitude_mm=[0,0,0]", "target.motion.nav_noise_mm=0"}), 0.02e-3);
}

// moving_pivot_track.yaml: pivot_track.csv, 30 Hz rows of a 4.2 s cycle, 4 mm
// along z and 1 mm along x (|A| = 4.12 mm), delivered 20 ms late: the same
// tracker, tau = 20 ms + half a row (16.7 ms). Its slow 0.5 mm drift along y
// adds under 0.06 mm.
TEST(MovingTarget, ARecordedTrackIsFollowedWithTheSameLag) {
  const double predicted = PredictedLag(0.02 + 0.5 / 30, std::hypot(4e-3, 1e-3), 4.2);
  EXPECT_NEAR(SteadyMaxError({}, "moving_pivot_track"), predicted, 0.1e-3);
  const Scenario s = LoadScenario(vfsim::testing::SourceTree() + "/scenarios/examples/moving_pivot_track.yaml", "", {});
  EXPECT_EQ(s.loop.target_motion.track.size(), 301u);
  // The resolved scenario names the track absolutely: it is written elsewhere.
  EXPECT_EQ(s.resolved["target"]["motion"]["track_csv"].as<std::string>(),
            vfsim::testing::SourceTree() + "/scenarios/examples/pivot_track.csv");
}

// What the controller sees lags the true target by the navigation's delay.
TEST(MovingTarget, TheMeasuredTargetIsTheTrueOneOfLatencyAndASampleAgo) {
  Ticks t;
  RunExample("moving_pivot", &t, {"target.motion.nav_noise_mm=0", "duration_s=2"});
  for (const TickRecord& k : t.all) {
    if (k.t_s < 0.1) continue;
    const double sample_t = std::floor((k.t_s - 0.02) * 60 + 1e-9) / 60;  // the newest sample taken by t - 20 ms
    const double z_expected = 5e-3 * std::sin(2 * kPi * sample_t / 4);
    ASSERT_NEAR(k.target_B.p_B.z() - k.target_true_B.p_B.z() + 5e-3 * std::sin(2 * kPi * k.t_s / 4), z_expected,
                1e-12)
        << "t " << k.t_s;
  }
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// hand.pace scales every scripted speed: a 60 mm stroke at 0.06 m/s peak
// lasts 2 pi A / (2 v) = pi s, at pace 2 half of it (the script's own clock).
TEST(HandPace, APaceOfTwoHalvesTheScriptsLength) {
  const std::string yaml =
      "duration_s: 0.05\nfixture: {units: [{kind: linear, frame: base, direction: [0, 1, 0]}]}\n"
      "hand:\n  imperfections: {variation: 0}\n  script:\n    - stroke: {amplitude_mm: 60, speed_mps: 0.06}\n";
  const std::string file = ::testing::TempDir() + "/vfsim_pace.yaml";
  std::ofstream(file) << yaml;
  for (double pace : {1.0, 2.0}) {
    const Scenario s = LoadScenario(file, "", {"hand.pace=" + ShortestDecimal(pace)});
    const RunOutcome o = RunInMemory(s, *LoadRobot(s));
    EXPECT_NEAR(o.result.hand_script_length_s, kPi / pace, 1e-9) << pace;
  }
}

}  // namespace
}  // namespace vfsim
