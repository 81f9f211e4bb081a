// The Mini45 model and the Sec. 2 processing chain, fed by hand.
#include "sim/sensor_chain.h"

#include <gtest/gtest.h>

#include "sim/kinematics.h"
#include "tests/sim/sim_test_support.h"

namespace vfsim {
namespace {

using testing::ModelPath;

// Feeds the chain a chosen tool-on-sensor wrench (MuJoCo's reading is minus it).
struct Bench {
  explicit Bench(const std::string& tool = "") : robot(ModelPath(), tool) {
    SetJointPositions(robot, testing::PaperJoints(), d.get());
    mj_kinematics(robot.m(), d.get());
  }
  // `samples` physics steps reading this wrench; the tick ends after them.
  void Feed(SensorChain& chain, const Vec6& tool_on_sensor_ft, int samples = 1) {
    Samples(chain, tool_on_sensor_ft, samples);
    chain.EndTick();
  }
  // The same without ending the tick.
  void Samples(SensorChain& chain, const Vec6& tool_on_sensor_ft, int samples = 1) {
    for (int i = 0; i < 3; ++i) {
      d->sensordata[robot.force_sensor_adr() + i] = -tool_on_sensor_ft[i];
      d->sensordata[robot.torque_sensor_adr() + i] = -tool_on_sensor_ft[3 + i];
    }
    for (int i = 0; i < samples; ++i) chain.Sample(d.get());
  }
  Mat3 R_B_ft() const { return SiteTransform(robot.m(), d.get(), robot.ft_site()).R; }
  RobotModel robot;
  DataPtr d = robot.MakeData();
};

// The Mini45 without noise or offset, and the raw tick (no mean, no filter):
// each test turns on what it is about.
SensorConfig Ideal() {
  SensorConfig c;
  c.force_noise_N = c.torque_noise_Nm = 0;
  c.force_offset_N = c.torque_offset_Nm = 0;
  c.mean_over_tick = false;
  c.lowpass_hz = 0;
  return c;
}

TEST(SensorChain, QuantisesToTheMini45sResolution) {
  Bench bench;
  SensorConfig c = Ideal();
  c.gravity_compensation = false;
  SensorChain chain(bench.robot, c, 1);
  bench.Feed(chain, Vec6::Zero(), 1000);  // tare
  ASSERT_TRUE(chain.tared());
  Vec6 w;
  w << 1.06, -0.2, 3.0, 0.0101, 0, -0.5;
  bench.Feed(chain, w);
  Vec6 expected;
  expected << 1.0, -0.25, 3.0, 4.0 / 376, 0, -188.0 / 376;  // nearest counts of 1/8 N, 1/376 N m
  EXPECT_LT((chain.reading_ft() - expected).norm(), 1e-12);
}

TEST(SensorChain, TareRemovesTheOffsetAndTheWeightAtTheTarePose) {
  Bench bench;
  SensorConfig c = Ideal();
  c.force_offset_N = 2.0;
  c.torque_offset_Nm = 0.05;
  c.force_resolution_N = c.torque_resolution_Nm = 0;  // isolate the tare
  SensorChain chain(bench.robot, c, 7);
  const Vec6 weight = chain.ToolWeight_ft(bench.R_B_ft());
  EXPECT_NEAR(weight.head<3>().norm(), 0.35 * 9.81, 1e-12);
  bench.Feed(chain, weight, 1000);
  EXPECT_LT(chain.processed_ft().norm(), 1e-12);
  Vec6 push;
  push << 0, 5, 0, 0, 0, 0;
  bench.Feed(chain, weight + push);
  EXPECT_LT((chain.processed_ft() - push).norm(), 1e-12);
}

TEST(SensorChain, ExpressesTheWrenchAboutTheTcpInTheTcpFrame) {
  Bench bench(testing::ToolPath("pointer"));
  SensorConfig c = Ideal();
  c.gravity_compensation = false;
  SensorChain chain(bench.robot, c, 1);
  bench.Feed(chain, Vec6::Zero(), 1000);
  Vec6 f;
  f << 1, 0, 0, 0, 0, 0;
  bench.Feed(chain, f);
  // TCP 0.28 m along the sensor's z (ft and TCP axes parallel): the moment of
  // f = x about the TCP is (p_ft - p_tcp) x f = (0, 0, -0.28) x (1, 0, 0).
  Vec6 expected;
  expected << 1, 0, 0, 0, -0.28, 0;
  EXPECT_LT((chain.Wrench_C() - expected).norm(), 1e-12);
}

// Sec. 2's "mean value calculation": the tick's wrench is the mean of the
// physics-rate samples since the last tick, each compensated on its own.
TEST(SensorChain, TheTicksWrenchIsTheMeanOfItsSamples) {
  Bench bench;
  SensorConfig c = Ideal();
  c.gravity_compensation = false;
  c.force_resolution_N = c.torque_resolution_Nm = 0;
  c.mean_over_tick = true;
  SensorChain chain(bench.robot, c, 1);
  bench.Feed(chain, Vec6::Zero(), 1000);  // tare
  const double f[] = {1, 2, 4, 8, 16, 32, 64};  // a tick of 7 samples: mean 127 / 7
  for (double v : f) {
    Vec6 w = Vec6::Zero();
    w[1] = v;
    w[5] = -v / 100;
    bench.Samples(chain, w);
  }
  EXPECT_EQ(chain.processed_ft()[1], 0) << "nothing is delivered before the tick ends";
  chain.EndTick();
  EXPECT_NEAR(chain.processed_ft()[1], 127.0 / 7, 1e-12);
  EXPECT_NEAR(chain.processed_ft()[5], -1.27 / 7, 1e-12);
  // The next tick starts afresh: one sample of 3 N.
  Vec6 w = Vec6::Zero();
  w[1] = 3;
  bench.Feed(chain, w);
  EXPECT_NEAR(chain.processed_ft()[1], 3, 1e-12);
  // Without the mean the tick reads its own step's sample only.
  c.mean_over_tick = false;
  SensorChain last(bench.robot, c, 1);
  bench.Feed(last, Vec6::Zero(), 1000);
  for (double v : f) {
    Vec6 x = Vec6::Zero();
    x[1] = v;
    bench.Samples(last, x);
  }
  last.EndTick();
  EXPECT_EQ(last.processed_ft()[1], 64);
}

// Sec. 2's "filtering" at the tick rate, against the step responses worked
// out by hand from the bilinear transform with a prewarped cut-off,
// K = tan(pi fc / fs). First order: y_n = 1 - p^n / (1 + K), p = (1 - K) / (1 + K).
TEST(SensorChain, TheFirstOrderLowPassHasTheBilinearStepResponse) {
  const double fs = 200, fc = 20, K = std::tan(kPi * fc / fs), p = (1 - K) / (1 + K);
  Butterworth6 lp(Butterworth6::Kind::kLowpass, 1, fc, fs);
  Vec6 step = Vec6::Ones();
  for (int n = 0; n < 40; ++n) EXPECT_NEAR(lp.Filter(step)[3], 1 - std::pow(p, n) / (1 + K), 1e-12) << n;
}

// Second order at fc = 20 Hz, fs = 200 Hz: K = tan(pi / 10) = 0.3249197, and
// the step response's first samples from the difference equation by hand,
// b0 = K^2 / (1 + sqrt2 K + K^2) = 0.0674553, b1 = 2 b0, b2 = b0,
// a1 = 2 (K^2 - 1) / (...) = -1.1429805, a2 = (1 - sqrt2 K + K^2) / (...) = 0.4128016:
// y0 = b0, y1 = 3 b0 - a1 y0, y2 = 4 b0 - a1 y1 - a2 y0.
TEST(SensorChain, TheSecondOrderLowPassHasTheButterworthStepAndCutOff) {
  const double b0 = 0.0674553, a1 = -1.1429805, a2 = 0.4128016;
  const double y0 = b0, y1 = 3 * b0 - a1 * y0, y2 = 4 * b0 - a1 * y1 - a2 * y0;
  Butterworth6 lp(Butterworth6::Kind::kLowpass, 2, 20, 200);
  const Vec6 step = Vec6::Ones();
  EXPECT_NEAR(lp.Filter(step)[0], y0, 1e-6);
  EXPECT_NEAR(lp.Filter(step)[0], y1, 1e-6);
  EXPECT_NEAR(lp.Filter(step)[0], y2, 1e-6);
  double y = 0;
  for (int n = 0; n < 200; ++n) y = lp.Filter(step)[0];
  EXPECT_NEAR(y, 1, 1e-9) << "unit gain at DC";
  // -3 dB at the cut-off: a 20 Hz sine settles to 1/sqrt2 of its amplitude.
  Butterworth6 sine(Butterworth6::Kind::kLowpass, 2, 20, 200);
  double sum_sq = 0;  // over whole periods (10 samples each) once settled: amplitude = rms sqrt2
  for (int n = 0; n < 2000; ++n) {
    Vec6 x = Vec6::Constant(std::sin(2 * kPi * 20 * n / 200.0 + 0.3));
    const double out = sine.Filter(x)[2];
    if (n >= 1000) sum_sq += out * out;
  }
  EXPECT_NEAR(std::sqrt(2 * sum_sq / 1000), 1 / std::sqrt(2.0), 1e-6);
}

// In the chain: mean, then the filter, once per tick.
TEST(SensorChain, FiltersTheTicksMeanAtTheTickRate) {
  Bench bench;
  SensorConfig c = Ideal();
  c.gravity_compensation = false;
  c.force_resolution_N = 0;
  c.mean_over_tick = true;
  c.lowpass_hz = 20;
  c.lowpass_order = 1;
  SensorChain chain(bench.robot, c, 1, 200);
  bench.Feed(chain, Vec6::Zero(), 1000);
  const double K = std::tan(kPi * 20 / 200), p = (1 - K) / (1 + K);
  Vec6 step = Vec6::Zero();
  step[0] = 2;
  for (int n = 0; n < 10; ++n) {
    bench.Feed(chain, step, n % 2 ? 8 : 7);  // ticks of 7 and 8 steps, all at 2 N
    EXPECT_NEAR(chain.processed_ft()[0], 2 * (1 - std::pow(p, n) / (1 + K)), 1e-12) << n;
  }
}

TEST(SensorChain, NoiseHasItsSizeAndFollowsTheSeed) {
  Bench bench;
  SensorConfig c;
  c.gravity_compensation = false;
  c.mean_over_tick = false;  // the raw samples' noise
  c.lowpass_hz = 0;
  SensorChain a(bench.robot, c, 11), b(bench.robot, c, 11), other(bench.robot, c, 12);
  double sum_sq = 0;
  const int n = 20000;
  bool all_same = true, any_different = false;
  for (int i = 0; i < n; ++i) {
    bench.Feed(a, Vec6::Zero());
    bench.Feed(b, Vec6::Zero());
    bench.Feed(other, Vec6::Zero());
    all_same &= a.reading_ft() == b.reading_ft();
    any_different |= a.reading_ft() != other.reading_ft();
    if (a.tared()) sum_sq += std::pow(a.processed_ft()[0], 2);
  }
  EXPECT_TRUE(all_same);
  EXPECT_TRUE(any_different);
  // sigma 1/8 N, quantised at 1/8 N: variance sigma^2 + q^2/12 (Sheppard).
  const double sigma = std::sqrt(sum_sq / (n - 77));
  EXPECT_NEAR(sigma, std::sqrt(1.0 / 64 + 1.0 / 64 / 12), 0.01);
}

TEST(SensorChain, FlagsOverloadAndNonFiniteValues) {
  Bench bench;
  SensorChain chain(bench.robot, Ideal(), 1);
  Vec6 big = Vec6::Zero();
  big[2] = 300;
  bench.Feed(chain, big);
  EXPECT_TRUE(chain.overloaded());
  SensorChain other(bench.robot, Ideal(), 1);
  Vec6 nan = Vec6::Zero();
  nan[4] = NAN;
  bench.Feed(other, nan);
  EXPECT_TRUE(other.non_finite());
}

}  // namespace
}  // namespace vfsim
