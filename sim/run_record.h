// What a run gives back: a record per controller tick (to a TickSink), and
// the run's result with its status, fault and safety record.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "controller/controller.h"
#include "controller/deviation_error.h"
#include "controller/enum_names.h"
#include "sim/robot_model.h"
#include "sim/safety_record.h"

namespace vfsim {

// One controller tick, as the run saw it.
struct TickRecord {
  long tick = 0;
  double t_s = 0;                   // run time of the tick (s)
  TickOutput control;               // what the law returned (its twists in C, its own error if any)
  Pose tcp_B, target_B;             // target_B: the target as the controller saw it
  Pose target_true_B;               // where it was (differs with a measured, moving target)
  DeviationError error;             // measured by the loop: the fixture's error against target_B
  DeviationError error_true;        // measured by the loop: against the true target
  Vec6 twist_cmd_B = Vec6::Zero();  // the commanded twist in the base frame (after the safety net)
  bool net_limited = false;         // the safety net limited the law's twist
  VecJ q, qdot, qdot_cmd;  // one per joint
  Vec6 hand_wrench_B = Vec6::Zero();  // the hand's wrench at the grip, base frame
  // The tissue's contact on the tool (sim/tissue.h), base frame, the torque
  // about the TCP, and its depth (m): zero without tissue or contact.
  Vec6 tissue_wrench_B = Vec6::Zero();
  double tissue_depth_m = 0;
  Pose hand_intended_B;             // where the hand means the grip to be
};

class TickSink {
 public:
  virtual ~TickSink() = default;
  virtual void OnTick(const TickRecord& record) = 0;
  // Called with the inputs of every physics step, settle and tare included,
  // just before mj_step2 (ctrl and xfrc_applied set). For benchmarks that
  // replay the same physics; empty by default.
  virtual void OnStepInputs(const mjData* /*d*/) {}
  // Called on every step of the run proper, right after mj_step1: d's
  // positions and kinematics are the state at run time t_run. Read only, for
  // renderers that sample the motion at their own rate; empty by default.
  virtual void OnState(double /*t_run*/, const mjData* /*d*/) {}
};

enum class RunStatus { kCompleted, kFault, kInterrupted };
enum class FaultKind { kNone, kNonFiniteSensor, kSensorOverload, kSimulationUnstable, kController,
                       kFixtureViolation, kFixtureDegenerate };
VFSIM_ENUM_NAMES(RunStatus, kRunStatusNames,
    {RunStatus::kCompleted, "completed"}, {RunStatus::kFault, "fault"}, {RunStatus::kInterrupted, "interrupted"})
VFSIM_ENUM_NAMES(FaultKind, kFaultKindNames,
    {FaultKind::kNone, "none"}, {FaultKind::kNonFiniteSensor, "non_finite_sensor"},
    {FaultKind::kSensorOverload, "sensor_overload"}, {FaultKind::kSimulationUnstable, "simulation_unstable"},
    {FaultKind::kController, "law_fault"}, {FaultKind::kFixtureViolation, "fixture_violation"},
    {FaultKind::kFixtureDegenerate, "fixture_degenerate"})

struct RunResult {
  RunStatus status = RunStatus::kCompleted;
  FaultKind fault = FaultKind::kNone;
  std::string fault_detail;
  double fault_time_s = -1;
  long steps = 0;       // physics steps of the run proper (after settle and tare)
  long ticks = 0;
  double sim_time_s = 0;
  double wall_time_s = 0;
  SafetyRecord safety;
  // After a fault the servo holds a zero velocity for fault_stop_s with the
  // hand let go (not after an unstable state, which cannot be stepped): how
  // the arm stopped. Negative: no stop phase ran.
  // How far the hand's script's clock got, and its length (-1: no hand): the
  // clock runs slower than the run's while the hand waits for the tool.
  double hand_script_s = -1, hand_script_length_s = -1;
  // Whether the hand's script finished; if not, whether its clock stalled
  // (waited more than kScriptStallS in all, the fixture holding the tool)
  // and whether the run was shorter than the script anyway.
  bool hand_script_finished() const { return hand_script_s < 0 || hand_script_s >= hand_script_length_s - 1e-9; }
  bool hand_script_stalled() const {
    return !hand_script_finished() && hand_script_s < sim_time_s - kScriptStallS;
  }
  bool duration_shorter_than_script() const { return hand_script_length_s > sim_time_s + 1e-9; }
  static constexpr double kScriptStallS = 0.1;
  double stop_max_joint_speed_radps = -1;
  double stop_final_joint_speed_radps = -1;
  // Who held the handle: "script" (the hand agent), "replay" (a recording),
  // "input" (SetHandInput's: a live device) or "none".
  const char* hand_source = "none";
};

}  // namespace vfsim
