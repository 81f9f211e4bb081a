// The scripted human hand. It holds the handle at the `grip` site through a
// spring-damper (the hand's impedance) and moves an intended grip pose along
// its script: strokes back and forth, rotations back and forth about an axis
// (the pivot), holds and pushes. Its wrench goes onto the handle body as a
// physical load, so the F/T sensor measures it with the tool's weight and
// inertia. A real hand is not perfect: a slowly varying off-axis force and
// torque, physiological tremor, and trial-to-trial variation, all drawn from
// the seed. Ranges and their basis: sim/README.md.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/robot_model.h"

namespace vfsim {

enum class HandMotion { kHold, kStroke, kRotate, kPush };
const char* ToString(HandMotion motion);

struct HandSegment {
  HandMotion motion = HandMotion::kHold;
  double duration_s = 1.0;  // hold, push; strokes and rotations last count cycles
  // kStroke: out along direction_B by amplitude_m and back, count times, peak
  // speed speed_mps (a cosine profile: s = A (1 - cos(w t)) / 2).
  Vec3 direction_B = Vec3::UnitY();
  double amplitude_m = 0.1;
  double speed_mps = 0.05;
  int count = 1;
  // kRotate: turn by angle_rad about axis_B through pivot_B and back, count
  // times, peak angular speed angular_speed_radps (same cosine profile).
  Vec3 axis_B = Vec3::UnitZ();
  Vec3 pivot_B = Vec3::Zero();
  double angle_rad = 2 * kPi;
  double angular_speed_radps = 0.5;
  // kPush: this wrench at the grip (base frame) on top of the impedance.
  Vec6 wrench_B = Vec6::Zero();
};

struct HandImpedance {
  double stiffness_N_per_m = 300;
  double damping_Ns_per_m = 20;
  double rot_stiffness_Nm_per_rad = 3;
  double rot_damping_Nms_per_rad = 0.2;
};

struct HandImperfections {
  double off_axis_force_N = 0.5;    // peak of the slow off-axis force
  double off_axis_torque_Nm = 0.05; // peak of the slow off-axis torque
  double drift_hz_min = 0.1, drift_hz_max = 0.5;  // how slowly those wander
  double tremor_force_N = 0.2;      // amplitude of physiological tremor
  double tremor_torque_Nm = 0.01;
  double tremor_hz_min = 8, tremor_hz_max = 12;
  double variation = 0.1;           // +- fraction on amplitude, speed, impedance per trial
};

// Throws std::invalid_argument naming the field.
void Validate(const HandSegment& segment, int index);
void Validate(const HandImpedance& impedance);
void Validate(const HandImperfections& imperfections);
// All of a hand: every segment, the impedance and the imperfections.
void Validate(const std::vector<HandSegment>& script, const HandImpedance& impedance,
              const HandImperfections& imperfections);

class HandAgent {
 public:
  // T_B_grip0: where the hand takes hold, at script time 0.
  HandAgent(std::vector<HandSegment> script, const HandImpedance& impedance,
            const HandImperfections& imperfections, std::uint64_t seed, const Transform& T_B_grip0);

  double duration_s() const { return duration_s_; }
  // The intended grip pose and its base-frame twist at script time t.
  Transform Intended(double t, Vec6* twist_B = nullptr) const;
  // The wrench the hand puts on the handle, [f; tau] at the grip point in the
  // base frame, for the grip's actual pose and base-frame twist.
  Vec6 Wrench(double t, const Transform& T_B_grip, const Vec6& twist_grip_B) const;

 private:
  struct Wander {  // a slow or tremor component: a * sin(2 pi f t + phase) along dir
    Vec3 dir = Vec3::Zero();
    double amplitude = 0, hz = 0, phase = 0;
    Vec3 At(double t) const;
  };
  // Which segment is active at t (-1: none) and its local time.
  int Locate(double t, double* local_t) const;

  std::vector<HandSegment> script_;
  std::vector<double> start_s_;  // segment start times
  Transform start_pose_;         // the grip's first pose; every segment returns to it
  double duration_s_ = 0;
  HandImpedance impedance_;
  Wander off_force_, off_torque_, tremor_force_, tremor_torque_;
};

}  // namespace vfsim
