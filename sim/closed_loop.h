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
#include "sim/command_delay.h"
#include "sim/hand_agent.h"
#include "sim/kinematics.h"
#include "sim/ring_monitor.h"
#include "sim/robot_model.h"
#include "sim/sensor_chain.h"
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

// What held the arm back during a run, each with its first time (-1: never).
// None of these stops a run: they are how it stays safe while going on.
struct SafetyRecord {
  // An input from outside the loop (a replay or a live device): the steps
  // its wrench was cut to the effort caps, and the first.
  long input_capped_steps = 0;
  double first_input_capped_s = -1;
  long twist_limited_ticks = 0;   // the controller's twist limits scaled the command
  double first_twist_limited_s = -1;
  long speed_limited_ticks = 0;   // a joint's speed limit scaled it
  long limited_ticks = 0;         // either of the two
  double first_speed_limited_s = -1;
  long joint_limit_ticks = 0;     // a joint approaching a position limit scaled it
  double first_joint_limit_s = -1;
  int first_limit_joint = -1;     // which joint, then
  long near_singular_ticks = 0;   // the Jacobian's sigma_min below the DLS threshold
  double first_near_singular_s = -1;
  double min_sigma = -1;          // the smallest sigma_min seen
  double target_jump_s = -1;      // when an injected target jump happened
  long fixture_violation_ticks = 0;  // |e_Vp| or |e_Vr| beyond the fixture's bound
  double first_fixture_violation_s = -1;
  double peak_violation_pos_m = 0, peak_violation_ori_rad = 0;  // the largest errors while beyond it
  double max_tcp_speed_mps = 0;   // the measured TCP speed (J qdot), largest at a tick
  double max_tcp_angular_radps = 0;
  RingRecord ring;                // the commanded twist above the hand's band: did the loop ring?
  // The law's own error against the loop's measurement, on ticks where the
  // law reported one: ticks beyond the tolerance, the first, the largest gap.
  long law_error_reported_ticks = 0;
  long law_error_mismatch_ticks = 0;
  double first_law_error_mismatch_s = -1;
  double max_law_error_gap_pos_m = 0, max_law_error_gap_ori_rad = 0;
  // The safety net limited the law's twist (beyond the limits it commanded).
  long net_limited_ticks = 0;
  double first_net_limited_s = -1;
  // Per boundary of the fixture, in order: ticks at or past it, the first,
  // the deepest it was passed and the closest the TCP came (m; negative
  // past it).
  struct BoundaryContact {
    long ticks = 0;
    double first_t_s = -1;
    double deepest_m = 0;
    double closest_m = std::numeric_limits<double>::infinity();
  };
  std::vector<BoundaryContact> boundaries;
};

// A law's reported error counts as differing from the measured one beyond
// these (m, rad): far above the rounding of the same computation, far below
// any error a table reports.
inline constexpr double kLawErrorTolerance_m = 1e-6, kLawErrorTolerance_rad = 1e-6;

// A target that moves, as a patient breathes, and what the controller sees
// of it: a navigation system's measurement (its rate, latency and noise).
struct TargetMotion {
  // True motion: p(t) = p_0 + amplitude_m sin(2 pi t / period_s).
  Vec3 amplitude_m = Vec3::Zero();
  double period_s = 4;
  // Measurement: samples of the true pose at nav_rate_hz (0: the true pose
  // every tick), each delivered nav_latency_s after it was taken, with white
  // noise of nav_noise_m per axis (drawn from the seed).
  double nav_rate_hz = 0;
  double nav_latency_s = 0;
  double nav_noise_m = 0;
  // Or a recorded track, as a navigation system delivers it: timestamped
  // offsets of the target from its pose (s, m, base frame), strictly
  // increasing in time. The rows are the measurements (their own rate): each
  // reaches the controller nav_latency_s after its time, with the noise; the
  // true target is the track interpolated linearly, held at its ends.
  std::vector<std::pair<double, Vec3>> track;
  bool moving() const { return amplitude_m.squaredNorm() > 0 || !track.empty(); }
  bool measured() const { return nav_rate_hz > 0 || !track.empty(); }
};

// A recorded hand, per physics step of the run proper: the wrench at the
// grip (N, N m, base frame) and the law's mode the person had chosen.
struct RecordedInput {
  std::vector<Vec6> wrench_B;
  std::vector<CompensationMode> mode;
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
  double bound_pos_m = 0.010, bound_ori_rad = 10 * kPi / 180;
  bool stop_on_violation = false;
  // The safety net's twist limits (the scenario's control.limits), applied
  // after every law.
  TwistLimits twist_limits;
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

// The hand's wrench from outside the loop, in place of the scripted hand: a
// live device (`vfsim live`) or a recording. Asked on every physics step of
// the run proper, n = 0, 1, ... at t_run = n dt; the wrench (N, N m; base
// frame, at the grip) acts beyond the sensor as the scripted hand's does,
// held to LoopConfig's input caps (the steps it cut are counted).
class HandInput {
 public:
  virtual ~HandInput() = default;
  virtual Vec6 Wrench(long step, double t_run, const Transform& T_grip_B, const Vec6& twist_grip_B) = 0;
  // The law's mode the person asks for from this step on (a key; its
  // replay), passed to Controller::SetMode; nullopt: no change. Asked just
  // before Wrench, every step.
  virtual std::optional<CompensationMode> RequestedMode(long /*step*/) { return std::nullopt; }
  // What then acted on the handle at that step, after the caps (to record).
  virtual void Applied(long /*step*/, const Vec6& /*wrench_B*/) {}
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
inline constexpr EnumName<RunStatus> kRunStatusNames[] = {
    {RunStatus::kCompleted, "completed"}, {RunStatus::kFault, "fault"}, {RunStatus::kInterrupted, "interrupted"}};
inline constexpr EnumName<FaultKind> kFaultKindNames[] = {{FaultKind::kNone, "none"},
                                                          {FaultKind::kNonFiniteSensor, "non_finite_sensor"},
                                                          {FaultKind::kSensorOverload, "sensor_overload"},
                                                          {FaultKind::kSimulationUnstable, "simulation_unstable"},
                                                          {FaultKind::kController, "law_fault"},
                                                          {FaultKind::kFixtureViolation, "fixture_violation"},
                                                          {FaultKind::kFixtureDegenerate, "fixture_degenerate"}};
inline const char* ToString(RunStatus status) { return NameIn(kRunStatusNames, status); }
inline const char* ToString(FaultKind fault) { return NameIn(kFaultKindNames, fault); }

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
  // The true target at t_run, and the one the navigation system reports then.
  Pose TrueTarget(double t_run) const;
  Pose MeasuredTarget(double t_run);
  // The TCP as the controller measures it (LoopConfig::joint_noise_rad).
  Transform MeasuredTcp();
  void ApplyHand(double t_run);
  long WarningCount() const;

  const RobotModel& robot_;
  LoopConfig config_;
  std::unique_ptr<Controller> controller_;
  VirtualFixture fixture_;        // what every error is measured against
  Pose target_B_;                 // the target at rest (the motion's centre)
  std::mt19937_64 nav_rng_;       // the navigation system's noise
  std::mt19937_64 joint_noise_rng_;  // LoopConfig::joint_noise_rad
  DataPtr measured_;                 // the measured joints' kinematics (with joint noise)
  long nav_sample_ = std::numeric_limits<long>::min();  // the index of the measurement held (none yet)
  Pose nav_target_B_;             // and its value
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
  SafetyRecord safety_;
  RingMonitor ring_;
  TickSink* sink_ = nullptr;
  long steps_per_s_ = 0;  // 1 / timestep, an integer (checked)
  long ticks_per_s_ = 0;
  bool sense_every_step_ = false;  // the tick's mean reads every physics step
};

}  // namespace vfsim
