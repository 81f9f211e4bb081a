// The stepping loop: 1538 Hz physics and servo, 200 Hz controller.
#include "sim/closed_loop.h"

#include "controller/number_format.h"
#include "controller/units.h"

#include "controller/parameter_check.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vfsim {

std::uint64_t SubSeed(std::uint64_t seed, std::uint64_t stream) {
  // SplitMix64 of (seed, stream): decorrelated streams from one user seed.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

namespace {

VecJ ReferenceScale(double max_error, int joints, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VecJ scale(joints);
  for (int j = 0; j < joints; ++j) scale[j] = 1 + max_error * unit(rng);
  return scale;
}

// Each joint's offset uniform in +-fraction of its rated speed (rad/s);
// exactly zero for fraction 0.
VecJ ReferenceOffset(double fraction, const VecJ& rated_radps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VecJ offset(rated_radps.size());
  for (int j = 0; j < rated_radps.size(); ++j) offset[j] = fraction * rated_radps[j] * unit(rng);
  return offset;
}

bool WholeHz(double rate) { return std::isfinite(rate) && rate >= 1 && std::abs(rate - std::lround(rate)) < 1e-6 * rate; }

// mj_step2, with or without its acceleration-stage sensors (mj_sensorAcc,
// whose mj_rnePostConstraint is most of a step's cost beyond the dynamics).
// MuJoCo 2.2's mj_step2 is fwdActuation, fwdAcceleration, fwdConstraint,
// sensorAcc, checkAcc, then Euler; the same without sensorAcc gives the same
// state bit for bit (tests/sim/closed_loop_test.cc replays it with mj_step).
// The implicit integrator has no public entry point in 2.2: mj_step2 there.
void Step2(const mjModel* m, mjData* d, bool sensors) {
  if (sensors || m->opt.integrator == mjINT_IMPLICIT) {
    mj_step2(m, d);
    return;
  }
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
  mj_checkAcc(m, d);
  mj_Euler(m, d);
}

// mj_step1, without mj_camlight when the model's cameras and lights are fixed
// in the world (RobotModel::camlight_static: the poses it would compute are
// the ones the first mj_forward left, which is what the renderer reads).
// MuJoCo 2.2's mj_step1 is checkPos, checkVel, fwdPosition, sensorPos,
// energyPos, fwdVelocity, sensorVel, energyVel, then the control callback;
// its mj_fwdPosition is kinematics, comPos, camlight, tendon, transmission,
// crb, factorM, collision, makeConstraint, projectConstraint. The same state
// bit for bit (tests/sim/closed_loop_test.cc replays it with mj_step).
void Step1(const mjModel* m, mjData* d, bool camlight) {
  if (camlight) {
    mj_step1(m, d);
    return;
  }
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_tendon(m, d);
  mj_transmission(m, d);
  mj_crb(m, d);
  mj_factorM(m, d);
  mj_collision(m, d);
  mj_makeConstraint(m, d);
  mj_projectConstraint(m, d);
  mj_sensorPos(m, d);
  mj_energyPos(m, d);
  mj_fwdVelocity(m, d);
  mj_sensorVel(m, d);
  mj_energyVel(m, d);
  if (mjcb_control) mjcb_control(m, d);
}

}  // namespace

bool Usable(const LoopConfig& c, const mjModel* m) {
  const double physics = 1.0 / m->opt.timestep;
  return WholeHz(physics) && WholeHz(c.control_rate_hz) && c.control_rate_hz <= physics + 0.5 &&
         IsNonNegative(c.settle_s) && IsNonNegative(c.fault_stop_s) && std::isfinite(c.stop_after_script_s) && IsPositive(c.servo.bandwidth_hz) &&
         IsNonNegative(c.servo.integral_corner_hz) && c.servo.velocity_scale_error >= 0 &&
         c.servo.velocity_scale_error < 1 && c.servo.velocity_offset_fraction >= 0 &&
         c.servo.velocity_offset_fraction < 1 && IsPositive(c.bound_pos_m) && IsPositive(c.bound_ori_rad) &&
         (c.joint_noise_rad.size() == 0 || (c.joint_noise_rad.allFinite() && c.joint_noise_rad.minCoeff() >= 0)) &&
         IsPositive(c.ring.cutoff_hz) && c.ring.cutoff_hz < c.control_rate_hz / 2 && IsPositive(c.ring.linear_mps) &&
         IsPositive(c.ring.angular_radps) && IsPositive(c.ring.window_s) && c.command_delay_steps >= 0 &&
         std::isfinite(c.boundary_pullback_per_s) && c.boundary_pullback_per_s >= 0 &&
         c.command_delay_steps <= std::lround(physics) && Usable(c.target_motion) && c.inject.target_jump_m.allFinite();
}

ClosedLoop::ClosedLoop(const RobotModel& robot, const LoopConfig& config,
                       std::unique_ptr<Controller> controller, VirtualFixture fixture, const Pose& target_B,
                       const VecJ& q0, std::optional<HandSpec> hand, std::uint64_t seed)
    : robot_(robot),
      config_(config),
      controller_(std::move(controller)),
      fixture_(std::move(fixture)),
      target_(config.target_motion, target_B, SubSeed(seed, 4)),
      joint_noise_rng_(SubSeed(seed, 6)),
      d_(robot.MakeData()),
      servo_(ServoGainsFromModel(robot, q0, config.servo, d_.get()), robot.tau_max(),
             robot.m()->opt.timestep, ReferenceScale(config.servo.velocity_scale_error, robot.joints(), SubSeed(seed, 3)),
             ReferenceOffset(config.servo.velocity_offset_fraction, robot.qdot_max(), SubSeed(seed, 5))),
      delay_(config.command_delay_steps, robot.joints()),
      sensor_(robot, config.sensor, SubSeed(seed, 1), config.control_rate_hz),
      hand_spec_(std::move(hand)),
      seed_(seed),
      ring_(config.ring, config.control_rate_hz) {
  VFSIM_DEMAND(controller_ != nullptr, "a controller");
  VFSIM_DEMAND(Usable(config_, robot.m()), "see Usable(LoopConfig) in sim/closed_loop.h");
  VFSIM_DEMAND(config_.joint_noise_rad.size() == 0 || config_.joint_noise_rad.size() == robot.joints(),
               "one joint noise per joint, or none");
  if (config_.joint_noise_rad.size() > 0 && config_.joint_noise_rad.maxCoeff() > 0) measured_ = robot.MakeData();
  steps_per_s_ = std::lround(1.0 / robot.m()->opt.timestep);
  ticks_per_s_ = std::lround(config_.control_rate_hz);
  sense_every_step_ = sensor_.samples_every_step();
  // Checked now, not when the hand takes hold after the tare.
  if (hand_spec_) {  // demanded now, not when the hand takes hold after the tare
    const HandSpec& h = *hand_spec_;
    VFSIM_DEMAND(IsPositive(h.pace), "a pace > 0");
    for (const HandSegment& segment : h.script) VFSIM_DEMAND(Usable(segment), ToString(segment.motion));
    VFSIM_DEMAND(Usable(h.impedance, h.imperfections, h.effort, h.perception), "see Usable in sim/hand_agent.h");
  }
  safety_.boundaries.resize(fixture_.boundaries().size());
  qdot_cmd_.setZero(robot.joints());
  if (config_.hand_replay) {
    replay_ = ReplayedInput(config_.hand_replay);
    input_ = replay_.get();
  }
  mjModel* m = const_cast<mjModel*>(robot.m());  // mj_resetData takes const
  mj_resetData(m, d_.get());
  SetJointPositions(robot, q0, d_.get());
  mj_forward(m, d_.get());
  // At rest qfrc_bias is the gravity torque; hold it from the first step.
  VecJ gravity(robot.joints());
  for (int j = 0; j < robot.joints(); ++j) gravity[j] = d_->qfrc_bias[robot.dof_adr(j)];
  servo_.Preload(gravity);
}

long ClosedLoop::WarningCount() const {
  long n = 0;
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_BADCTRL, mjWARN_INERTIA})
    n += d_->warning[w].number;
  return n;
}

void ClosedLoop::ApplyHand(double t_run) {
  const mjModel* m = robot_.m();
  const int body = robot_.handle_body();
  const Transform T_grip = SiteTransform(m, d_.get(), robot_.grip_site());
  mjtNum v[6];  // MuJoCo's order: angular, then linear; world-aligned, at the site
  mj_objectVelocity(m, d_.get(), mjOBJ_SITE, robot_.grip_site(), v, 0);
  const Vec6 twist_grip_B = Stack(Vec3(v[3], v[4], v[5]), Vec3(v[0], v[1], v[2]));
  if (input_) {
    if (const std::optional<CompensationMode> mode = input_->RequestedMode(run_step_)) controller_->SetMode(*mode);
    hand_wrench_B_ = input_->Wrench(run_step_, t_run, T_grip, twist_grip_B);
    if (!hand_wrench_B_.allFinite()) hand_wrench_B_.setZero();  // a device's garbage is no push
    const double f = hand_wrench_B_.head<3>().norm(), tau = hand_wrench_B_.tail<3>().norm();
    // Cut only beyond a relative 1e-12, so that a wrench cut once (a
    // recording of one) passes unchanged: a replay repeats it bit for bit.
    const double cap_f = config_.input_max_force_N, cap_tau = config_.input_max_torque_Nm;
    if (f > cap_f * (1 + 1e-12) || tau > cap_tau * (1 + 1e-12)) {
      hand_wrench_B_ *= std::min(f > cap_f ? cap_f / f : 1.0, tau > cap_tau ? cap_tau / tau : 1.0);
      safety_.input_capped.Note(t_run);
    }
    input_->Applied(run_step_, hand_wrench_B_);
  } else {
    hand_wrench_B_ = hand_->Step(m->opt.timestep, t_run, T_grip, twist_grip_B);
  }
  // xfrc_applied acts at the body's centre of mass: move the torque there.
  const Vec3 com(d_->xipos[3 * body], d_->xipos[3 * body + 1], d_->xipos[3 * body + 2]);
  const Vec3 f = hand_wrench_B_.head<3>();
  const Vec3 tau = hand_wrench_B_.tail<3>() + (T_grip.p - com).cross(f);
  for (int i = 0; i < 3; ++i) {
    d_->xfrc_applied[6 * body + i] = f[i];
    d_->xfrc_applied[6 * body + 3 + i] = tau[i];
  }
}

FaultKind ClosedLoop::Step(Phase phase, double t_run, TickRecord* tick, bool sense_next,
                           std::string* detail) {
  const mjModel* m = robot_.m();
  if (t_run >= 0 && config_.inject.qvel_nan_at_s >= 0 && t_run >= config_.inject.qvel_nan_at_s)
    d_->qvel[0] = NAN;
  const long warnings = WarningCount();
  Step1(m, d_.get(), !robot_.camlight_static());
  if (WarningCount() != warnings) {
    *detail = "MuJoCo reported a bad state in mj_step1 (qpos/qvel)";
    return FaultKind::kSimulationUnstable;
  }
  if (phase == Phase::kRun && sink_) sink_->OnState(t_run, d_.get());
  if (t_run >= 0 && config_.inject.sensor_nan_at_s >= 0 && t_run >= config_.inject.sensor_nan_at_s)
    d_->sensordata[robot_.force_sensor_adr()] = NAN;
  if (t_run >= 0 && config_.inject.sensor_saturate_at_s >= 0 && t_run >= config_.inject.sensor_saturate_at_s)
    d_->sensordata[robot_.force_sensor_adr() + 2] = 2 * config_.sensor.force_range_N;
  if (phase == Phase::kSettle) {  // the sensor is read from the tare on
    const VecJ tau = servo_.Update(delay_.Push(qdot_cmd_), JointVelocities(robot_, d_.get()));
    for (int j = 0; j < robot_.joints(); ++j) d_->ctrl[robot_.actuator(j)] = tau[j];
    Step2(m, d_.get(), sense_next);
    ReadTissue();
    return WarningCount() != warnings ? FaultKind::kSimulationUnstable : FaultKind::kNone;
  }
  // The tare averages every step; a run reads the sensor at its ticks (every
  // step for the tick's mean). The noise generator advances either way.
  if (phase == Phase::kTare || tick || sense_every_step_)
    sensor_.Sample(d_.get());
  else
    sensor_.Skip();
  if (tick) sensor_.EndTick();
  if (sensor_.non_finite()) {
    *detail = "the F/T sensor returned a non-finite value";
    return FaultKind::kNonFiniteSensor;
  }
  if (sensor_.overloaded()) {
    *detail = "the F/T sensor exceeded its range";
    return FaultKind::kSensorOverload;
  }
  if (tick)
    if (const FaultKind f = Tick(t_run, tick, detail); f != FaultKind::kNone) return f;
  if (tick && config_.stop_on_violation && safety_.fixture_violation.count > 0) {
    qdot_cmd_.setZero();
    *detail = "the deviation error passed the fixture's bound (" + Fixed(tick->control.error.pos_m * 1e3, 3) + " mm, " +
              Fixed(RadToDeg(tick->control.error.ori_rad), 3) + " deg)";
    return FaultKind::kFixtureViolation;
  }
  const VecJ tau = servo_.Update(delay_.Push(qdot_cmd_), JointVelocities(robot_, d_.get()));
  for (int j = 0; j < robot_.joints(); ++j) d_->ctrl[robot_.actuator(j)] = tau[j];
  if (phase == Phase::kRun && (hand_ || input_)) ApplyHand(t_run);
  if (sink_) sink_->OnStepInputs(d_.get());
  Step2(m, d_.get(), sense_next);
  ReadTissue();
  if (WarningCount() != warnings) {
    *detail = "MuJoCo reported a bad state in mj_step2 (qacc)";
    return FaultKind::kSimulationUnstable;
  }
  return FaultKind::kNone;
}

FaultKind ClosedLoop::Tick(double t_run, TickRecord* rec, std::string* detail) {
  const FaultInjection& inj = config_.inject;
  if (inj.target_jump_at_s >= 0 && t_run >= inj.target_jump_at_s && safety_.target_jump_s < 0) {
    target_.Shift(inj.target_jump_m);
    safety_.target_jump_s = t_run;
  }
  // mj_step1 has just computed the kinematics and Jacobian data of this state.
  const Transform T_tcp = MeasuredTcp();
  rec->t_s = t_run;
  rec->tcp_B = ToPose(T_tcp);
  rec->target_true_B = target_.True(t_run);
  rec->target_B = target_.Measured(t_run);
  // A law must not throw (controller.h); one that does is the law's fault,
  // stopped and recorded like any other, not the end of the run's log.
  bool law_threw = false;
  std::string threw;
  try {
    Vec6 wrench_C = sensor_.Wrench_C();
    if (config_.tissue_seen == TissueSeen::kHandOnly)  // the oracle: the true contact taken out
      wrench_C -= Rotate6(T_tcp.R.transpose(), tissue_.wrench_B);
    rec->control = controller_->Tick({rec->tcp_B, rec->target_B, wrench_C, t_run});
  } catch (const std::exception& e) {
    rec->control = TickOutput{};
    law_threw = true;
    threw = e.what();
    threw = threw.substr(0, threw.find('\n'));  // a Python error's first line, without its traceback
  }
  rec->q = JointPositions(robot_, d_.get());
  rec->qdot = JointVelocities(robot_, d_.get());
  rec->hand_wrench_B = hand_wrench_B_;
  rec->tissue_wrench_B = tissue_.wrench_B;
  rec->tissue_depth_m = tissue_.depth_m;
  if (tissue_.contacts > 0) {
    safety_.tissue_contact.Note(t_run);
    safety_.max_tissue_force_N = std::max(safety_.max_tissue_force_N, tissue_.wrench_B.head<3>().norm());
    safety_.max_tissue_depth_m = std::max(safety_.max_tissue_depth_m, tissue_.depth_m);
  }
  if (hand_) rec->hand_intended_B = ToPose(hand_->IntendedNow());
  const auto stop = [&](FaultKind fault, const std::string& why) {
    qdot_cmd_.setZero();
    rec->qdot_cmd = qdot_cmd_;
    *detail = why;
    return fault;
  };
  if (law_threw)
    return stop(FaultKind::kController, "the law threw at t = " + Fixed(t_run, 3) + " s: " + threw);
  // The simulator measures: the fixture's error from the poses, whatever the
  // law did (the paper's law computes the same, with the same normalised poses).
  const Pose tcp{rec->tcp_B.p_B, rec->tcp_B.q_B.normalized()};
  ProjectionPair P;
  if (!EvaluateFixture(fixture_, tcp, Pose{rec->target_B.p_B, rec->target_B.q_B.normalized()}, &P, &rec->error))
    return stop(FaultKind::kFixtureDegenerate, "the fixture's units became dependent at t = " + Fixed(t_run, 3) + " s");
  rec->error_true = rec->error;
  if (config_.target_motion.measured())
    EvaluateFixture(fixture_, tcp, Pose{rec->target_true_B.p_B, rec->target_true_B.q_B.normalized()}, &P,
                    &rec->error_true);
  if (const DeviationError& told = rec->control.error; told.reported()) {
    ++safety_.law_error_reported_ticks;
    const double gap_pos = std::abs(told.pos_m - rec->error.pos_m), gap_ori = std::abs(told.ori_rad - rec->error.ori_rad);
    // A NaN (a NaN reported) or infinite gap (one half reported) counts as beyond.
    if (!(gap_pos <= kLawErrorTolerance_m && gap_ori <= kLawErrorTolerance_rad))
      safety_.law_error_mismatch.Note(t_run);
    if (!(gap_pos <= safety_.max_law_error_gap_pos_m)) safety_.max_law_error_gap_pos_m = gap_pos;
    if (!(gap_ori <= safety_.max_law_error_gap_ori_rad)) safety_.max_law_error_gap_ori_rad = gap_ori;
  }
  if (rec->control.faults != kFaultNone) {
    std::string what;
    const std::pair<std::uint32_t, const char*> bits[] = {{kFaultNonFiniteInput, "non-finite input"},
                                                          {kFaultBadQuaternion, "an orientation far from unit length"},
                                                          {kFaultDegenerateFixture, "a degenerate fixture"},
                                                          {kFaultNonFiniteOutput, "non-finite twist"}};
    for (const auto& [bit, name] : bits)
      if (rec->control.faults & bit) what += (what.empty() ? "" : ", ") + std::string(name);
    if (what.empty()) what = "a fault (bits " + std::to_string(rec->control.faults) + ")";
    return stop(FaultKind::kController, "the law flagged " + what + " at t = " + Fixed(t_run, 3) + " s");
  }
  if (!rec->control.twist_cmd_C.allFinite() || !rec->control.compensation_C.allFinite())
    return stop(FaultKind::kController, "non-finite twist at t = " + Fixed(t_run, 3) + " s");

  // The fixture's boundaries, under every law: near one the linear motion
  // toward it falls to zero at it, and past it the compensation pulls back
  // (keeping its priority under the limits). Each is measured once a tick, at
  // the TCP and, with a shaft, along the tool's axis. A shaft point moves
  // with the TCP and the turn (v + w x r); what the limit takes from it is
  // the twist's least change, a turn of 1 rad/s counted as 1 mm/s
  // (kShaftTurnLength): nearly all of it a turn about the tip wherever the
  // point has a lever arm, so the tip keeps to its guidance and the shaft
  // stops turning into the region.
  Vec6 law_twist_C = rec->control.twist_cmd_C, compensation_C = rec->control.compensation_C;
  if (!fixture_.boundaries().empty()) {
    constexpr double kShaftTurnLength = 1e-3;  // m
    Vec3 v_comp = T_tcp.R * compensation_C.head<3>();
    Vec3 v_hand = T_tcp.R * law_twist_C.head<3>() - v_comp;
    Vec3 w_B = T_tcp.R * law_twist_C.tail<3>();
    bool turned = false;  // w_B changed (else the law's turn is kept bit for bit)
    const Vec3 shaft_B = -T_tcp.R.col(2);
    Boundary::ToolPoints& points = tool_points_;
    for (std::size_t i = 0; i < fixture_.boundaries().size(); ++i) {
      const Boundary& b = fixture_.boundaries()[i];
      SafetyRecord::BoundaryContact& c = safety_.boundaries[i];
      // Looked at: any point that may be within the influence or nearer than the record.
      const int n = b.Near(tcp.p_B, shaft_B, rec->target_B, c.closest_m, &points);
      double nearest = points[0].at.d_m;
      for (int k = 1; k < n; ++k) nearest = std::min(nearest, points[k].at.d_m);
      c.closest_m = std::min(c.closest_m, nearest);
      if (nearest <= 0) {
        c.contact.Note(t_run);
        c.deepest_m = std::max(c.deepest_m, -nearest);
      }
      if (!b.spec().enforce) continue;
      v_hand = b.Limit(v_hand, points[0].at, 0);
      v_comp = b.Limit(v_comp, points[0].at, config_.boundary_pullback_per_s);
      for (int k = 1; k < n; ++k) {
        const ToolPoint& q = points[k];
        const Vec3 v = v_hand + v_comp + w_B.cross(q.r_B);
        const double change = (b.Limit(v, q.at, config_.boundary_pullback_per_s) - v).dot(q.at.toward_B);
        if (change == 0) continue;
        const Vec3 lever = q.r_B.cross(q.at.toward_B);
        const double share = 1 / (1 + lever.squaredNorm() / (kShaftTurnLength * kShaftTurnLength));
        v_hand += share * change * q.at.toward_B;
        w_B += share * change / (kShaftTurnLength * kShaftTurnLength) * lever;
        turned = true;
      }
    }
    compensation_C.head<3>() = T_tcp.R.transpose() * v_comp;
    law_twist_C.head<3>() = T_tcp.R.transpose() * (v_hand + v_comp);
    if (turned) law_twist_C.tail<3>() = T_tcp.R.transpose() * w_B;
  }

  // One safety net under every law: the scenario's twist limits (the law's
  // compensation first), then the joints' speed limits.
  const Vec6 twist_C = SafetyNet(law_twist_C, compensation_C, config_.twist_limits, &rec->net_limited);
  if (rec->net_limited) safety_.net_limited.Note(t_run);
  rec->twist_cmd_B = Rotate6(T_tcp.R, twist_C);
  const MatJ J = TcpJacobian(robot_, d_.get());
  JointCommandReport report;
  qdot_cmd_ = TwistToJointVelocity(robot_, J, rec->twist_cmd_B, rec->q, config_.dls, &report);
  rec->qdot_cmd = qdot_cmd_;
  ring_.Add(rec->twist_cmd_B);

  const Vec6 measured = J * rec->qdot;
  safety_.max_tcp_speed_mps = std::max(safety_.max_tcp_speed_mps, measured.head<3>().norm());
  safety_.max_tcp_angular_radps = std::max(safety_.max_tcp_angular_radps, measured.tail<3>().norm());
  const bool twist_limited = rec->control.saturated || rec->net_limited;
  if (twist_limited) safety_.twist_limited.Note(t_run);
  if (report.speed_limited) safety_.speed_limited.Note(t_run);
  safety_.limited_ticks += twist_limited || report.speed_limited;
  if (report.at_joint_limit) {
    if (safety_.joint_limit.count == 0) safety_.first_limit_joint = report.limiting_joint;
    safety_.joint_limit.Note(t_run);
  }
  if (report.damped) safety_.near_singular.Note(t_run);
  const DeviationError& e = rec->error;
  if (e.pos_m > config_.bound_pos_m || e.ori_rad > config_.bound_ori_rad) {
    safety_.fixture_violation.Note(t_run);
    safety_.peak_violation_pos_m = std::max(safety_.peak_violation_pos_m, e.pos_m);
    safety_.peak_violation_ori_rad = std::max(safety_.peak_violation_ori_rad, e.ori_rad);
  }
  if (safety_.min_sigma < 0 || report.sigma_min < safety_.min_sigma) safety_.min_sigma = report.sigma_min;
  return FaultKind::kNone;
}

void ClosedLoop::ReadTissue() {
  if (robot_.tissue_geoms().empty()) return;
  tissue_ = TissueContactNow(robot_.m(), d_.get(), robot_.tissue_geoms(), TcpTransform(robot_, d_.get()).p);
}

Transform ClosedLoop::MeasuredTcp() {
  if (!measured_) return TcpTransform(robot_, d_.get());  // exact: no draws, the run as without
  std::normal_distribution<double> unit(0.0, 1.0);
  VecJ q = JointPositions(robot_, d_.get());
  for (int j = 0; j < q.size(); ++j) q[j] += config_.joint_noise_rad[j] * unit(joint_noise_rng_);
  return ForwardKinematics(robot_, q, measured_.get());
}

RunResult ClosedLoop::Run(double duration_s, TickSink* sink, const std::atomic<bool>* stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  sink_ = sink;
  RunResult result;
  const mjModel* m = robot_.m();
  const double dt = m->opt.timestep;
  std::string detail;
  const auto stop_on = [&](FaultKind fault, double t) {
    qdot_cmd_.setZero();
    result.status = RunStatus::kFault;
    result.fault = fault;
    result.fault_detail = detail;
    result.fault_time_s = t;
  };

  // Before the clock starts: hold still while the servo settles, then tare.
  const long preroll = std::lround(config_.settle_s / dt);
  for (long n = 0; result.status == RunStatus::kCompleted && (n < preroll || !sensor_.tared()); ++n) {
    // From the last settle step on, every step's successor reads the sensor
    // (the tare's steps, then the run's first tick).
    const FaultKind f = Step(n < preroll ? Phase::kSettle : Phase::kTare, -1, nullptr, n + 1 >= preroll, &detail);
    if (f != FaultKind::kNone) stop_on(f, 0);
  }
  if (hand_spec_ && !input_) {  // an input from outside replaces the script
    std::vector<HandSegment> script = hand_spec_->script;
    for (HandSegment& seg : script) seg.speed_mps *= hand_spec_->pace, seg.angular_speed_radps *= hand_spec_->pace;
    hand_.emplace(std::move(script), hand_spec_->impedance, hand_spec_->imperfections,
                  SubSeed(seed_, 2), SiteTransform(m, d_.get(), robot_.grip_site()), hand_spec_->effort,
                  hand_spec_->perception);
  }

  const long total = std::lround(duration_s * steps_per_s_);
  long tick = 0;
  TickRecord rec;
  double script_done_t = -1;  // run time at which the hand's script finished (-1: not yet)
  for (long n = 0; result.status == RunStatus::kCompleted && n < total; ++n) {
    const double t = static_cast<double>(n) / steps_per_s_;
    // Tick k runs on the first step n with n / steps_per_s >= k / ticks_per_s.
    const bool tick_due = n * ticks_per_s_ >= tick * steps_per_s_;
    if (tick_due && stop && stop->load()) {
      result.status = RunStatus::kInterrupted;
      break;
    }
    if (tick_due && hand_ && config_.stop_after_script_s >= 0) {  // a run as long as the hand's motion
      if (script_done_t < 0 && hand_->script_time_s() >= hand_->duration_s() - 1e-9) script_done_t = t;
      if (script_done_t >= 0 && t >= script_done_t + config_.stop_after_script_s - 1e-9) break;
    }
    rec.tick = tick;
    rec.t_s = -1;  // set by the tick, if the step got that far
    run_step_ = n;
    const long next_tick = tick + (tick_due ? 1 : 0);
    const bool sense_next = sense_every_step_ || (n + 1) * ticks_per_s_ >= next_tick * steps_per_s_;
    const FaultKind f = Step(Phase::kRun, t, tick_due ? &rec : nullptr, sense_next, &detail);
    result.steps = n + 1;
    if (f != FaultKind::kNone) stop_on(f, t);
    if (tick_due && rec.t_s >= 0) {  // every tick that ran is logged, faulted or not
      ++tick;
      if (sink) sink->OnTick(rec);
    }
  }
  result.hand_source = replay_ ? "replay" : input_ ? "input" : hand_ ? "script" : "none";
  if (hand_) {
    result.hand_script_s = hand_->script_time_s();
    result.hand_script_length_s = hand_->duration_s();
  }
  if (result.status == RunStatus::kFault && result.fault != FaultKind::kSimulationUnstable) {
    // Stop safely: a zero velocity command, the hand's force gone. Not logged
    // as ticks; the summary says how fast the arm still moved.
    qdot_cmd_.setZero();
    const int body = robot_.handle_body();
    for (int i = 0; i < 6; ++i) d_->xfrc_applied[6 * body + i] = 0;
    hand_.reset();
    input_ = nullptr;
    double peak = 0, last = 0;
    std::string ignored;
    const long stop_steps = std::lround(config_.fault_stop_s * steps_per_s_);
    for (long n = 0; n < stop_steps; ++n) {
      if (Step(Phase::kSettle, -1, nullptr, false, &ignored) != FaultKind::kNone) break;
      last = JointVelocities(robot_, d_.get()).cwiseAbs().maxCoeff();
      peak = std::max(peak, last);
    }
    result.stop_max_joint_speed_radps = peak;
    result.stop_final_joint_speed_radps = last;
  }
  result.ticks = tick;
  safety_.ring = ring_.Record();
  result.safety = safety_;
  result.sim_time_s = static_cast<double>(result.steps) / steps_per_s_;
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace vfsim
