// The wrist F/T sensor and its processing chain (Sec. 2): what an ATI Mini45
// reports (the tool-side wrench plus a zero offset, noise and quantisation,
// clipped at its range), then what the paper's software does with it: bias
// removal at the start (tare), an optional low-pass filter, compensation of
// the tool's weight as its orientation changes, and the transformation to the
// TCP point and the control frame C. The sensor's noise is a process of the
// physics step; the wrench is read (Sample) on the steps someone uses it, and
// Skip keeps the noise stream in step on the others.
#pragma once

#include <cstdint>
#include <random>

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
  double lowpass_hz = 0;       // first-order low-pass; 0 = off
  bool gravity_compensation = true;
};

// Throws std::invalid_argument naming the field.
void Validate(const SensorConfig& config);

class SensorChain {
 public:
  SensorChain(const RobotModel& robot, const SensorConfig& config, std::uint64_t seed);

  // One physics step. Reads MuJoCo's force/torque sensors (the parent-on-
  // child wrench at site `ft`) and the ft site's orientation from d.
  void Sample(const mjData* d);
  // One physics step nobody reads: the noise generator advances exactly as
  // Sample's would, so the readings that are taken do not depend on which
  // steps were read. Only valid with the low-pass off (it filters every step).
  void Skip();

  bool tared() const { return tare_count_ >= tare_samples_; }
  bool overloaded() const { return overloaded_; }  // latched
  bool non_finite() const { return non_finite_; }  // latched

  // The tool-on-sensor wrench in the ft frame as the sensor reports it
  // (offset, noise, quantisation), [f; tau] (N, N m).
  const Vec6& reading_ft() const { return reading_ft_; }
  // After tare, filter and gravity compensation, in the ft frame.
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
  double lowpass_alpha_ = 1.0;
  int tare_samples_ = 1;
  int tare_count_ = 0;
  Vec6 tare_sum_ = Vec6::Zero();
  Vec6 bias_ft_ = Vec6::Zero();
  Vec6 reading_ft_ = Vec6::Zero();
  Vec6 processed_ft_ = Vec6::Zero();
  bool overloaded_ = false;
  bool non_finite_ = false;
};

}  // namespace vfsim
