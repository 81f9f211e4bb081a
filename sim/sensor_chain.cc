// The Mini45 and the Sec. 2 processing chain.
#include "sim/sensor_chain.h"

#include "controller/parameter_check.h"

#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vfsim {


SensorChain::SensorChain(const RobotModel& robot, const SensorConfig& config, std::uint64_t seed, double tick_rate_hz)
    : robot_(robot), config_(config), rng_(seed), lowpass_(Butterworth6::Kind::kLowpass, config.lowpass_order, config.lowpass_hz, tick_rate_hz) {
  const SensorConfig& c = config_;
  VFSIM_DEMAND(IsPositive(c.force_range_N) && IsPositive(c.torque_range_Nm) && IsNonNegative(c.force_resolution_N) &&
                   IsNonNegative(c.torque_resolution_Nm) && IsNonNegative(c.force_noise_N) &&
                   IsNonNegative(c.torque_noise_Nm) && IsNonNegative(c.force_offset_N) &&
                   IsNonNegative(c.torque_offset_Nm) && IsNonNegative(c.tare_s),
               "ranges > 0; resolutions, noise, offsets and the tare finite and >= 0");
  const mjModel* m = robot.m();
  const double dt = m->opt.timestep;
  gravity_B_ = Vec3(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  tare_samples_ = std::max(1, static_cast<int>(std::lround(config_.tare_s / dt)));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 3; ++i) offset_ft_[i] = config_.force_offset_N * unit(rng_);
  for (int i = 3; i < 6; ++i) offset_ft_[i] = config_.torque_offset_Nm * unit(rng_);
}

double SensorChain::Quantise(double value, double resolution) const {
  return resolution > 0 ? resolution * std::round(value / resolution) : value;
}

Vec6 SensorChain::ToolWeight_ft(const Mat3& R_B_ft) const {
  const Vec3 f = robot_.tool_mass_kg() * (R_B_ft.transpose() * gravity_B_);
  return Stack(f, robot_.tool_com_ft().cross(f));
}

void SensorChain::Sample(const mjData* d) {
  // MuJoCo reports the parent's (the sensor's) wrench on the child (the tool
  // side); the sensor feels the opposite: the tool's wrench on it.
  Vec6 true_ft;
  for (int i = 0; i < 3; ++i) {
    true_ft[i] = -d->sensordata[robot_.force_sensor_adr() + i];
    true_ft[3 + i] = -d->sensordata[robot_.torque_sensor_adr() + i];
  }
  if (!true_ft.allFinite()) non_finite_ = true;
  for (int i = 0; i < 6; ++i) {
    const bool force = i < 3;
    const double noisy = true_ft[i] + offset_ft_[i] +
                         (force ? config_.force_noise_N : config_.torque_noise_Nm) * unit_normal_(rng_);
    const double range = force ? config_.force_range_N : config_.torque_range_Nm;
    if (std::abs(noisy) > range) overloaded_ = true;
    reading_ft_[i] = Quantise(std::clamp(noisy, -range, range),
                              force ? config_.force_resolution_N : config_.torque_resolution_Nm);
  }
  if (!reading_ft_.allFinite()) non_finite_ = true;

  const Transform T_B_ft = SiteTransform(robot_.m(), d, robot_.ft_site());
  const Vec6 weight = config_.gravity_compensation ? ToolWeight_ft(T_B_ft.R) : Vec6::Zero();
  if (!tared()) {
    // Bias = mean(reading - weight) with the robot held still and the hand off.
    tare_sum_ += reading_ft_ - weight;
    if (++tare_count_ == tare_samples_) bias_ft_ = tare_sum_ / tare_samples_;
    return;
  }
  compensated_ft_ = reading_ft_ - bias_ft_ - weight;
  tick_sum_ += compensated_ft_;
  ++tick_count_;
}

void SensorChain::Skip() {
  assert(tared() && !config_.mean_over_tick);
  for (int i = 0; i < 6; ++i) unit_normal_(rng_);
}

void SensorChain::EndTick() {
  if (!tared()) return;
  // Off, the mean of one sample is that sample exactly (sum / 1).
  const Vec6 tick = config_.mean_over_tick && tick_count_ > 0 ? Vec6(tick_sum_ / tick_count_) : compensated_ft_;
  tick_sum_.setZero();
  tick_count_ = 0;
  processed_ft_ = lowpass_.Filter(tick);
}

Vec6 SensorChain::Wrench_C() const {
  // About the TCP: tau_tcp = tau_ft + r x f, r from the TCP to the ft origin.
  const Transform& T_ft_tcp = robot_.T_ft_tcp();
  const Vec3 f_ft = processed_ft_.head<3>();
  const Vec3 tau_tcp_ft = processed_ft_.tail<3>() + (-T_ft_tcp.p).cross(f_ft);
  const Mat3 R_tcp_ft = T_ft_tcp.R.transpose();
  return Stack(R_tcp_ft * f_ft, R_tcp_ft * tau_tcp_ft);
}

}  // namespace vfsim
