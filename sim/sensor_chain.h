// The wrist F/T sensor and its processing chain (Sec. 2): what an ATI Mini45
// reports (the tool-side wrench plus a zero offset, noise and quantisation,
// clipped at its range), then what the paper's software does with it: bias
// removal at the start (tare), compensation of the tool's weight as its
// orientation changes, the mean of the samples of each controller tick
// ("mean value calculation"), a low-pass filter at the tick rate
// ("filtering"), and the transformation to the TCP point and the control
// frame C. The sensor's noise is a process of the physics step: the wrench is
// sampled (Sample) on the steps someone uses it, Skip keeps the noise stream
// in step on the others, and EndTick forms what the controller reads.
#pragma once

#include <cstdint>
#include <random>

#include "sim/filters.h"
#include "sim/robot_model.h"

namespace vfsim {

struct SensorConfig {
  // ATI Mini45, SI-290-10 calibration.
  double force_range_N = 290;                 // |f_i| beyond: overload
  double torque_range_Nm = 10;                // |tau_i| beyond: overload
  double force_resolution_N = 1.0 / 8;        // one count
  double torque_resolution_Nm = 1.0 / 376;
  // White noise before quantisation, standard deviation per axis. ATI's
  // resolution figure is about the noise floor; one count is our assumption.
  double force_noise_N = 1.0 / 8;
  double torque_noise_Nm = 1.0 / 376;
  // Strain-gauge zero offset, uniform in +-these per axis, drawn from the
  // seed. The tare removes it; ours, to make the tare do something.
  double force_offset_N = 2.0;
  double torque_offset_Nm = 0.05;
  // Processing (the paper's software).
  double tare_s = 0.2;         // averaging window at the start, robot still
  // The tick's wrench is the mean of the physics-rate samples since the last
  // tick (7 or 8 at 1538 / 200 Hz); false: the sample of the tick's step.
  bool mean_over_tick = true;
  // Butterworth low-pass of that order (1 or 2) at the controller's rate,
  // cut-off lowpass_hz; 0 = off. 15 Hz, order 2: the highest cut-off at which
  // every paper experiment stays free of ringing at twice its admittance
  // (sim/README.md, "Sensor chain").
  double lowpass_hz = 15;
  int lowpass_order = 2;
  bool gravity_compensation = true;
};

class SensorChain {
 public:
  // tick_rate_hz: the controller's rate, at which EndTick runs and the
  // low-pass filters.
  SensorChain(const RobotModel& robot, const SensorConfig& config, std::uint64_t seed, double tick_rate_hz = 200);

  // One physics step. Reads MuJoCo's force/torque sensors (the parent-on-
  // child wrench at site `ft`) and the ft site's orientation from d: before
  // the tare is complete it is averaged into the bias; after, compensated and
  // kept for the tick (the latest, and in the tick's mean).
  void Sample(const mjData* d);
  // One physics step nobody reads: the noise generator advances exactly as
  // Sample's would, so the readings that are taken do not depend on which
  // steps were read. Only valid without the tick's mean (it reads every step).
  void Skip();
  // The controller's tick: the samples since the last tick become its wrench
  // (their mean, or the latest), through the low-pass: processed_ft().
  void EndTick();
  // Whether every physics step must be sampled (the tick's mean needs them).
  bool samples_every_step() const { return config_.mean_over_tick; }

  bool tared() const { return tare_count_ >= tare_samples_; }
  bool overloaded() const { return overloaded_; }  // latched
  bool non_finite() const { return non_finite_; }  // latched

  // The tool-on-sensor wrench in the ft frame as the sensor reports it
  // (offset, noise, quantisation), [f; tau] (N, N m).
  const Vec6& reading_ft() const { return reading_ft_; }
  // The last tick's wrench after tare, gravity compensation, mean and
  // filter, in the ft frame.
  const Vec6& processed_ft() const { return processed_ft_; }
  // gamma for the controller: the processed wrench about the TCP point,
  // expressed in C (the TCP frame). Zero until tared.
  Vec6 Wrench_C() const;

  // The tool's weight as a wrench on the sensor, in the ft frame, for the
  // given ft orientation: f = m R_B_ft^T g_B, tau = c_ft x f.
  Vec6 ToolWeight_ft(const Mat3& R_B_ft) const;

 private:
  double Quantise(double value, double resolution) const;

  const RobotModel& robot_;
  SensorConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  Vec6 offset_ft_ = Vec6::Zero();
  Vec3 gravity_B_ = Vec3::Zero();
  Butterworth6 lowpass_;
  int tare_samples_ = 1;
  int tare_count_ = 0;
  Vec6 tare_sum_ = Vec6::Zero();
  Vec6 bias_ft_ = Vec6::Zero();
  Vec6 reading_ft_ = Vec6::Zero();
  Vec6 compensated_ft_ = Vec6::Zero();  // the latest sample, tared and compensated
  Vec6 tick_sum_ = Vec6::Zero();        // the samples of this tick so far
  int tick_count_ = 0;
  Vec6 processed_ft_ = Vec6::Zero();
  bool overloaded_ = false;
  bool non_finite_ = false;
};

}  // namespace vfsim
