// The scripted human hand. It holds the handle at the `grip` site through a
// spring-damper (the hand's impedance) and moves an intended grip pose along
// its script: strokes back and forth, rotations back and forth about an axis
// (the pivot), holds and pushes. It does not know where the fixture is: only
// the motion the script makes (along a stroke, about a rotation's axis) is
// anchored in space; across it the intention follows the grip, and the hand
// steers back only what it perceives, the part of the deviation beyond its
// perception threshold (HandPerception). It adapts as a person does
// (HandEffort): its effort is capped at comfortable levels, its intention
// waits for the tool when the tool is held back, it turns a tool mostly with
// the wrist, and the forearm rests some of its weight on the handle. Its
// wrench goes onto the handle body as a physical load, so the F/T sensor
// measures it with the tool's weight and inertia. A real hand is not perfect:
// a slowly varying off-axis force and torque, physiological tremor, and
// trial-to-trial variation, all drawn from the seed. Ranges and their basis:
// sim/README.md.
#pragma once

#include <cstdint>
#include <vector>

#include "controller/enum_names.h"
#include "controller/units.h"
#include "sim/robot_model.h"

namespace vfsim {

enum class HandMotion { kHold, kStroke, kRotate, kPush, kRelease };
VFSIM_ENUM_NAMES(HandMotion, kHandMotionNames,
    {HandMotion::kHold, "hold"}, {HandMotion::kStroke, "stroke"}, {HandMotion::kRotate, "rotate"},
    {HandMotion::kPush, "push"}, {HandMotion::kRelease, "release"})

struct HandSegment {
  HandMotion motion = HandMotion::kHold;
  double duration_s = 1.0;  // hold, push, release; strokes and rotations last count cycles
  // kRelease: the hand lets go of the handle: no wrench at all (no grip, no
  // forearm weight, no tremor) for duration_s.
  // kStroke: out along direction_B by amplitude_m and back, count times, peak
  // speed speed_mps (a cosine profile: s = A (1 - cos(w t)) / 2).
  Vec3 direction_B = Vec3::UnitY();
  double amplitude_m = 0.15;
  double speed_mps = 0.05;
  int count = 1;
  // kRotate: turn by angle_rad about axis_B through pivot_B and back, count
  // times, peak angular speed angular_speed_radps (same cosine profile).
  Vec3 axis_B = Vec3::UnitZ();
  Vec3 pivot_B = Vec3::Zero();
  double angle_rad = 2 * kPi;
  double angular_speed_radps = DegToRad(30);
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

// How a person adapts to the tool (defaults and their basis: sim/README.md).
struct HandEffort {
  // Caps on the hand's own effort (impedance, wrist and bias; not a scripted
  // push): |f| <= max_force_N, |tau| <= max_torque_Nm, scaled down whole.
  double max_force_N = 20;
  double max_torque_Nm = 1.5;
  // The intention waits for the tool: during strokes and rotations the
  // script's clock runs at full rate while the intended grip leads the actual
  // one by less than half of these, slows linearly beyond, and stops at them.
  double max_lead_m = 0.1;
  double max_lead_rad = DegToRad(20);
  // The share of a turn's moment about its axis that the wrist makes as a
  // couple about that axis, rather than by pulling the grip around (0: all
  // by the lever, whose pull also tips a tilted tool about the pivot).
  double wrist_share = 0.8;
  // A steady force of bias_N along bias_direction_B (base frame; default
  // down: the part of the forearm's weight that rests on the handle).
  double bias_N = 0;
  Vec3 bias_direction_B = -Vec3::UnitZ();
};

// What a person perceives of where the tool is against where they mean it to
// be, across the scripted motion: a deviation below the threshold goes
// unnoticed (the intention follows the grip there); beyond it the hand's
// stiffness acts on the excess, so the tool is steered back to the threshold,
// gently (the force grows from zero with the excess). 0: the intention is
// anchored in space across the motion too. Basis: sim/README.md.
struct HandPerception {
  double threshold_m = 0.010;                // position of the grip
  double threshold_rad = DegToRad(5);      // orientation of the grip
};

// What a segment must be for the agent to follow it: a duration, speed and
// count > 0, a non-zero direction or axis and amplitude or angle, all
// finite. The agent's constructor demands it (InvariantError); the scenario
// loader refuses a file's segment that is not, naming its key.
bool Usable(const HandSegment& segment);
// A script's length on its own clock at a pace (its strokes' and rotations'
// speeds times pace; holds and pushes as given), before any trial's variation.
double ScriptDuration(const std::vector<HandSegment>& script, double pace = 1);
// The same for the rest of a hand: springs > 0, damping, imperfections and
// thresholds >= 0, frequency bands 0 < min <= max, variation < 1, efforts
// > 0, a wrist share in [0, 1], a non-zero bias direction.
bool Usable(const HandImpedance& impedance, const HandImperfections& imperfections, const HandEffort& effort,
            const HandPerception& perception);

class HandAgent {
 public:
  // T_B_grip0: where the hand takes hold, at script time 0.
  HandAgent(std::vector<HandSegment> script, const HandImpedance& impedance,
            const HandImperfections& imperfections, std::uint64_t seed, const Transform& T_B_grip0,
            const HandEffort& effort = {}, const HandPerception& perception = {});

  // The script's length on its own clock (longer in run time if it waits).
  double duration_s() const { return duration_s_; }
  // The scripted grip pose and its base-frame twist at script time t: where
  // the hand means the grip to be, were it where the script began.
  Transform Intended(double t, Vec6* twist_B = nullptr) const;
  // What the hand means the grip to be with the grip at T_B_grip moving at
  // twist_grip_B: the scripted pose along the motion, across it the grip's
  // own pose up to the perception threshold (twist_int: the scripted twist
  // along the motion, the grip's across it). Segment i as Locate gives it.
  Transform Perceived(int i, const Transform& T_scripted, const Vec6& twist_scripted, const Transform& T_B_grip,
                      const Vec6& twist_grip_B, Vec6* twist_int) const;
  // The wrench the hand puts on the handle, [f; tau] at the grip point in the
  // base frame, for the grip's actual pose and base-frame twist, with the
  // script's clock at t (open loop: the clock is the caller's).
  Vec6 Wrench(double t, const Transform& T_B_grip, const Vec6& twist_grip_B) const;

  // The closed-loop hand, one physics step of dt at run time t: the wrench
  // for this step, then the script's clock advances by dt times the rate at
  // which the intention waits for the tool (1 when it keeps up, 0 at the
  // maximum lead).
  Vec6 Step(double dt, double t, const Transform& T_B_grip, const Vec6& twist_grip_B);
  double script_time_s() const { return script_t_; }
  // Where the hand meant the grip to be at the last Step (the scripted pose
  // before the first).
  Transform IntendedNow() const { return intended_now_; }
  // The rate at which the script's clock runs for this grip pose.
  double WaitRate(const Transform& T_B_grip) const;

 private:
  struct Wander {  // a slow or tremor component: a * sin(2 pi f t + phase) along dir
    Vec3 dir = Vec3::Zero();
    double amplitude = 0, hz = 0, phase = 0;
    Vec3 At(double t) const;
  };
  // Perceived in two parts, so that a step computes the pose once for both
  // the clock's rate and the wrench: the pose, with what the twist needs of
  // it, then the twist.
  struct Perception {
    Transform T;                  // the intended pose
    Vec3 along_p, along_r;        // the motion's directions (zero where none)
    Vec3 dp, dr;                  // the grip's deviation across the motion
    bool beyond_p = false, beyond_r = false;  // past the perception threshold
  };
  Perception Perceive(int i, const Transform& T_scripted, const Transform& T_B_grip) const;
  Vec6 PerceivedTwist(const Perception& p, const Vec6& twist_scripted, const Vec6& twist_grip_B) const;
  // Which segment is active at t (-1: none) and its local time.
  int Locate(double t, double* local_t) const;
  // The rotation vector that turns the grip onto the intention, which both
  // of the next two read (a step computes it once).
  static Vec3 TurnToIntention(const Transform& T_int, const Transform& T_B_grip);
  // The wrench for segment i (-1: none) with the intention T_int moving at
  // twist_int (already scaled by the clock's rate), the imperfections at run
  // time t_run.
  Vec6 WrenchAt(int i, const Transform& T_int, const Vec6& twist_int, double t_run, const Transform& T_B_grip,
                const Vec6& twist_grip_B, const Vec3& turn) const;
  // The clock's rate in segment i for the intention T_int and the grip.
  double RateFor(int segment, const Transform& T_int, const Transform& T_B_grip, const Vec3& turn) const;

  std::vector<HandSegment> script_;
  std::vector<double> start_s_;  // segment start times
  Transform start_pose_;         // the grip's first pose; every segment returns to it
  double duration_s_ = 0;
  HandImpedance impedance_;
  HandEffort effort_;
  HandPerception perception_;
  double script_t_ = 0;
  Transform intended_now_;
  Wander off_force_, off_torque_, tremor_force_, tremor_torque_;
};

}  // namespace vfsim
