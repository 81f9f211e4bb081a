// The ring diagnostic on commanded twists made by hand: a sustained
// oscillation above the hand's band rings, a hand's own motion (slow strokes,
// tremor) and a step in the command do not.
#include "sim/ring_monitor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vfsim {
namespace {

const double kRate = 200;

Vec6 Twist(double v, double w) {
  Vec6 t = Vec6::Zero();
  t[1] = v;
  t[5] = w;
  return t;
}

// The high-pass's gain |H| = 1 / sqrt(1 + (fc' / f')^8) at the prewarped
// frequencies f' = tan(pi f / fs): about 1 at 58 Hz, (2/20)^4 at 2 Hz.
TEST(Butterworth, TheFourthOrderHighPassPassesTheRingAndStopsTheHand) {
  const auto gain = [](double f) {
    Butterworth6 hp(Butterworth6::Kind::kHighpass, 4, 20, kRate);
    double sum_sq = 0;
    const int settle = 2000, n = 4000;
    for (int k = 0; k < settle + n; ++k) {
      const double y = hp.Filter(Vec6::Constant(std::sin(2 * kPi * f * k / kRate)))[0];
      if (k >= settle) sum_sq += y * y;
    }
    return std::sqrt(2 * sum_sq / n);
  };
  const auto analytic = [](double f) {
    const double r = std::tan(kPi * 20 / kRate) / std::tan(kPi * f / kRate);
    return 1 / std::sqrt(1 + std::pow(r, 8));
  };
  for (double f : {2.0, 10.0, 20.0, 58.0, 80.0}) EXPECT_NEAR(gain(f), analytic(f), 0.003) << f << " Hz";
  EXPECT_NEAR(gain(20), 1 / std::sqrt(2.0), 0.003);
  EXPECT_LT(gain(2), 2e-4);
  EXPECT_GT(gain(58), 0.99);
}

TEST(RingMonitor, ASustainedOscillationAboveTheHandsBandRings) {
  RingMonitor m(RingLimits{}, kRate);
  for (int k = 0; k < 20 * 200; ++k) {  // a 0.25 rad/s turn with 0.03 rad/s at 58 Hz on it
    const double t = k / kRate;
    m.Add(Twist(0, 0.25 * std::sin(2 * kPi * 0.05 * t) + 0.03 * std::sin(2 * kPi * 58 * t)));
  }
  const RingRecord r = m.Record();
  EXPECT_TRUE(r.rings);
  EXPECT_NEAR(r.hf_rms_angular_radps, 0.03 / std::sqrt(2.0), 0.001);
  EXPECT_NEAR(r.frequency_hz, 58, 1);
  EXPECT_EQ(r.windows, 40);
  EXPECT_EQ(r.ringing_windows, 40);
}

TEST(RingMonitor, AHandsStrokesAndTremorDoNotRing) {
  RingMonitor m(RingLimits{}, kRate);
  for (int k = 0; k < 20 * 200; ++k) {  // 40 mm/s strokes, 10 Hz tremor of 5 mm/s, 0.2 rad/s turning
    const double t = k / kRate;
    m.Add(Twist(0.04 * std::sin(2 * kPi * 0.1 * t) + 0.005 * std::sin(2 * kPi * 10 * t), 0.2 * std::sin(0.3 * t)));
  }
  const RingRecord r = m.Record();
  EXPECT_FALSE(r.rings);
  // The tremor through the high-pass: 0.056 of it at 10 Hz (|H| as above), 0.2 mm/s rms.
  EXPECT_NEAR(r.hf_rms_linear_mps, 0.005 * 0.056 / std::sqrt(2.0), 0.00002);
  EXPECT_EQ(r.ringing_windows, 0);
}

// A step of 75 mm/s (a target 15 mm off under k_V = 5/s) has a transient
// above 20 Hz in its first window only: not a sustained oscillation.
TEST(RingMonitor, AStepInTheCommandIsNotARing) {
  RingMonitor m(RingLimits{}, kRate);
  for (int k = 0; k < 2 * 200; ++k) m.Add(Twist(0.075 * std::exp(-5.0 * k / kRate), 0));
  const RingRecord r = m.Record();
  EXPECT_FALSE(r.rings);
  EXPECT_EQ(r.windows, 4);
  EXPECT_LE(r.ringing_windows, 1);
}

// Chatter: a brief buzz larger than half the command is counted window by
// window (the run does not ring: it is not sustained), with the worst
// window's time, block and frequency; the same buzz on a command ten times
// larger is under the share, and a command's own 2 Hz content is not chatter.
TEST(RingMonitor, ABriefBuzzLargerThanHalfTheCommandChattersWithItsTimeAndFrequency) {
  RingMonitor m(RingLimits{}, kRate);
  for (int k = 0; k < 10 * 200; ++k) {  // 12 mm/s, and 13 mm/s amplitude at 23 Hz from t = 4 to 5 s
    const double t = k / kRate;
    m.Add(Twist(0.012 + (t >= 4 && t < 5 ? 0.013 * std::sin(2 * kPi * 23 * t) : 0), 0));
  }
  const RingRecord r = m.Record();
  EXPECT_FALSE(r.rings);
  EXPECT_EQ(r.chatter.windows, 2);
  EXPECT_FALSE(r.chatter.angular);
  EXPECT_GE(r.chatter.t_s, 4.0 - 1e-9);
  EXPECT_LT(r.chatter.t_s, 5.0);
  EXPECT_NEAR(r.chatter.frequency_hz, 23, 1.5);
  EXPECT_GT(r.chatter.hf_rms, 0.5 * r.chatter.command_rms);

  RingMonitor big(RingLimits{}, kRate);
  for (int k = 0; k < 10 * 200; ++k) {
    const double t = k / kRate;
    big.Add(Twist(0.12 + (t >= 4 && t < 5 ? 0.013 * std::sin(2 * kPi * 23 * t) : 0), 0));
  }
  EXPECT_EQ(big.Record().chatter.windows, 0);
  EXPECT_LT(big.Record().chatter.t_s, 0);

  RingMonitor slow(RingLimits{}, kRate);
  for (int k = 0; k < 10 * 200; ++k) slow.Add(Twist(0.04 * std::sin(2 * kPi * 2 * k / kRate), 0));
  EXPECT_EQ(slow.Record().chatter.windows, 0);
}

}  // namespace
}  // namespace vfsim
