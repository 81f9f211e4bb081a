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
  void Feed(SensorChain& chain, const Vec6& tool_on_sensor_ft, int samples = 1) {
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

SensorConfig Ideal() {
  SensorConfig c;
  c.force_noise_N = c.torque_noise_Nm = 0;
  c.force_offset_N = c.torque_offset_Nm = 0;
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

TEST(SensorChain, LowPassHasItsTimeConstant) {
  Bench bench;
  SensorConfig c = Ideal();
  c.gravity_compensation = false;
  c.force_resolution_N = 0;
  c.lowpass_hz = 10;
  SensorChain chain(bench.robot, c, 1);
  bench.Feed(chain, Vec6::Zero(), 1000);
  Vec6 step = Vec6::Zero();
  step[0] = 1;
  const int tau_steps = static_cast<int>(std::lround(1538 / (2 * kPi * 10)));  // 24.5
  bench.Feed(chain, step, tau_steps);
  EXPECT_NEAR(chain.processed_ft()[0], 1 - std::exp(-1.0), 0.02);
}

TEST(SensorChain, NoiseHasItsSizeAndFollowsTheSeed) {
  Bench bench;
  SensorConfig c;
  c.gravity_compensation = false;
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
