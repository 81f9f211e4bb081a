// The closed loop of Fig. 3 on the simulated arm. MuJoCo steps at 1538 Hz;
// every step the servo turns the held joint-velocity command into torques and
// the hand pushes on the handle; at 200 Hz the controller ticks on the first
// step at or after t_k = k / 200 s, reads the sensor chain's wrench and the
// TCP pose, and its twist becomes the next joint-velocity command.
// mj_step1 -> sensors -> controller -> ctrl, xfrc_applied -> mj_step2.
// The wrench is evaluated only on the steps that read it (the tare, the
// ticks; every step for the sensor's mean over a tick): the physics is the same.
#pragma once

#include <atomic>
#include <limits>
#include <memory>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "controller/admittance_controller.h"
#include "controller/boundary.h"
#include "controller/controller.h"
#include "controller/units.h"
#include "sim/command_delay.h"
#include "sim/hand_agent.h"
#include "sim/hand_input.h"
#include "sim/kinematics.h"
#include "sim/ring_monitor.h"
#include "sim/robot_model.h"
#include "sim/tissue.h"
#include "sim/run_record.h"
#include "sim/safety_record.h"
#include "sim/sensor_chain.h"
#include "sim/target_motion.h"
#include "sim/velocity_servo.h"

namespace vfsim {

// Deliberate faults, for tests and fault drills. Negative: never.
struct FaultInjection {
  double sensor_nan_at_s = -1;       // the F/T sensor returns NaN from then on
  double sensor_saturate_at_s = -1;  // the F/T sensor reads beyond its range from then on
  double qvel_nan_at_s = -1;         // the simulation state goes bad (MuJoCo's warning)
  double target_jump_at_s = -1;      // the target moves by target_jump_m, once
  Vec3 target_jump_m = Vec3::Zero();
};

struct LoopConfig {
  double control_rate_hz = 200;  // the outer loop (Sec. 5)
  double settle_s = 0.1;         // before the clock starts: the servo settles...
  double fault_stop_s = 0.5;     // after a fault: zero velocity command, hand off, for this long
  // >= 0: the run ends this long after the hand's script finished (its clock
  // runs slower while the hand waits for the tool), duration_s then the
  // longest it may last; < 0: the run lasts duration_s.
  double stop_after_script_s = -1;
  // Physics steps between a tick's command and the servo acting on it
  // (CommandDelay); 0: the same step. The paper's arm: sim/README.md.
  int command_delay_steps = 0;
  // The joint angles the controller reads (rad, one per joint; empty: exact)
  // are off the arm's true ones by white noise of this standard deviation,
  // drawn at every tick from the seed; the TCP pose the law, the command's
  // frame and the loop's errors read is their forward kinematics, as the
  // paper's tables are its controller's own (Eq. 19). Exact by default (no
  // documented source sets it for the PA10: scenarios/paper/DISCUSSION.md).
  VecJ joint_noise_rad;
  // The fixture's deviation bound: a tick whose |e_Vp| or |e_Vr| passes it is
  // a violation, counted in the safety record; with stop_on_violation, a
  // fault that stops the run.
  double bound_pos_m = 0.010, bound_ori_rad = DegToRad(10);
  bool stop_on_violation = false;
  // The safety net's twist limits (the scenario's control.limits), applied
  // after every law.
  TwistLimits twist_limits;
  // Past one of the fixture's boundaries the loop pulls the TCP back at this
  // rate times the depth (1/s): the scenario's k_V, the compensation's rate.
  double boundary_pullback_per_s = 5.0;
  // While the tool touches tissue (the model's tissue geoms): what the law is
  // given, the sensor's sum or the hand's wrench alone (sim/tissue.h).
  TissueSeen tissue_seen = TissueSeen::kSum;
  // What counts as the loop ringing (RingMonitor): recorded, not a fault.
  RingLimits ring;
  ServoConfig servo;
  DlsConfig dls;
  SensorConfig sensor;           // ...then sensor.tare_s of tare, then t = 0
  FaultInjection inject;
  TargetMotion target_motion;
  // A recorded hand (hand.replay), replayed in place of the script; zero
  // after its end. Null: none.
  std::shared_ptr<const RecordedInput> hand_replay;
  // What an input from outside the loop (a replay, a live device) may apply:
  // the scenario's hand.effort caps, |f| and |tau| scaled down whole.
  double input_max_force_N = HandEffort{}.max_force_N;
  double input_max_torque_Nm = HandEffort{}.max_torque_Nm;
};

// What the loop can run: whole-Hz physics and control rates, the control
// rate up to the physics rate, a command delay of at most a second, the
// ring monitor's cut-off below half the control rate, times, rates and
// bounds finite and > 0 (or >= 0 where 0 means off). The constructor
// demands it (InvariantError); the scenario's bounds are the schema's.
bool Usable(const LoopConfig& config, const mjModel* m);

struct HandSpec {
  std::vector<HandSegment> script;
  double pace = 1;  // every stroke's and rotation's peak speed times this
  HandImpedance impedance;
  HandImperfections imperfections;
  HandEffort effort;
  HandPerception perception;
};

// Splits one scenario seed into independent streams for each random source.
std::uint64_t SubSeed(std::uint64_t seed, std::uint64_t stream);

class ClosedLoop {
 public:
  // Puts the arm at q0 (rad) and holds it there. `hand` empty: nobody holds
  // the handle. `fixture`: what the loop measures every error against (the
  // scenario's), whatever the law does with it.
  ClosedLoop(const RobotModel& robot, const LoopConfig& config, std::unique_ptr<Controller> controller,
             VirtualFixture fixture, const Pose& target_B, const VecJ& q0, std::optional<HandSpec> hand,
             std::uint64_t seed);
  // The paper's laws, measured against their own fixture.
  ClosedLoop(const RobotModel& robot, const LoopConfig& config, AdmittanceController controller,
             const Pose& target_B, const VecJ& q0, std::optional<HandSpec> hand, std::uint64_t seed)
      : ClosedLoop(robot, config, std::make_unique<AdmittanceController>(controller), controller.fixture(),
                   target_B, q0, std::move(hand), seed) {}

  // Settles, tares, then runs for duration_s, calling sink on every tick.
  // `stop` (may be null) is polled every tick: set, the run ends interrupted.
  RunResult Run(double duration_s, TickSink* sink, const std::atomic<bool>* stop = nullptr);
  // The hand's wrench comes from `input` (not owned; outlives Run) instead of
  // the script or the config's replay. Before Run.
  void SetHandInput(HandInput* input) { input_ = input; }

  const mjData* data() const { return d_.get(); }
  const SensorChain& sensor() const { return sensor_; }

 private:
  // Before t = 0 the arm settles (sensor unread), then the sensor tares.
  enum class Phase { kSettle, kTare, kRun };
  // One physics step with the held command, and the controller tick if `tick`
  // is given; returns a fault, if any. `sense_next`: the next step reads the
  // F/T sensor, so this step's mj_step2 evaluates it (MuJoCo computes the
  // acceleration-stage sensors there); otherwise it is left out.
  FaultKind Step(Phase phase, double t_run, TickRecord* tick, bool sense_next, std::string* detail);
  // The controller tick: fills *rec and the held joint-velocity command.
  // A fault of the law or of the fixture (the command is then zero), or kNone.
  FaultKind Tick(double t_run, TickRecord* rec, std::string* detail);
  // The TCP as the controller measures it (LoopConfig::joint_noise_rad).
  Transform MeasuredTcp();
  void ReadTissue();  // tissue_, after a step's mj_step2
  void ApplyHand(double t_run);
  long WarningCount() const;

  const RobotModel& robot_;
  LoopConfig config_;
  std::unique_ptr<Controller> controller_;
  VirtualFixture fixture_;        // what every error is measured against
  TargetTracker target_;         // the target, true and as the navigation system reports it
  std::mt19937_64 joint_noise_rng_;  // LoopConfig::joint_noise_rad
  DataPtr measured_;                 // the measured joints' kinematics (with joint noise)
  DataPtr d_;
  VelocityServo servo_;
  CommandDelay delay_;
  SensorChain sensor_;
  std::optional<HandSpec> hand_spec_;
  std::optional<HandAgent> hand_;
  std::unique_ptr<HandInput> replay_;  // LoopConfig::hand_replay's, if any
  HandInput* input_ = nullptr;         // the input in use: replay_'s or SetHandInput's
  long run_step_ = 0;                  // the physics step of the run proper under way
  std::uint64_t seed_;
  VecJ qdot_cmd_;  // zero, one per joint, from the constructor on
  Vec6 hand_wrench_B_ = Vec6::Zero();
  TissueContact tissue_;  // the tissue's contact on the tool at the end of the last step
  SafetyRecord safety_;
  Boundary::ToolPoints tool_points_;  // a tick's points near each boundary: a buffer, made once
  RingMonitor ring_;
  TickSink* sink_ = nullptr;
  long steps_per_s_ = 0;  // 1 / timestep, an integer (checked)
  long ticks_per_s_ = 0;
  bool sense_every_step_ = false;  // the tick's mean reads every physics step
};

}  // namespace vfsim
