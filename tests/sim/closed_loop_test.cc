// The closed loop on the simulated arm: tick schedule, holding, guidance under
// a push, gravity compensation, and faults.
#include "sim/closed_loop.h"

#include "controller/parameter_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "tests/sim/sim_test_support.h"

namespace vfsim {
namespace {

using testing::kPa10Joints;
using testing::Deg;
using testing::ModelPath;
using testing::PaperJointsExact;
using testing::PaperTarget;

struct Recorder : TickSink {
  std::vector<TickRecord> ticks;
  void OnTick(const TickRecord& r) override { ticks.push_back(r); }
};

VirtualFixture LineAlongBaseY() {
  return VirtualFixture({{UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 1, 0), "l1"}});
}

ControllerConfig Control(CompensationMode mode, double c_V) {
  ControllerConfig c;
  c.mode = mode;
  c.gains = AdmittanceGains::LinearAngular(0.005, 0.05, c_V);
  c.k_V_per_s = 5;
  c.deadband = Deadband{};  // these tests are about the laws; tools/fault_test has the band's
  return c;
}

// A perfect hand: no imperfections, no trial variation.
HandSpec PerfectHand(std::vector<HandSegment> script) {
  HandSpec h;
  h.script = std::move(script);
  h.imperfections.off_axis_force_N = h.imperfections.off_axis_torque_Nm = 0;
  h.imperfections.tremor_force_N = h.imperfections.tremor_torque_Nm = 0;
  h.imperfections.variation = 0;
  // Anchored in space across the motion too (perception thresholds 0): the
  // hand's equilibria are then the impedance's alone.
  h.perception.threshold_m = h.perception.threshold_rad = 0;
  return h;
}

const RobotModel& Robot() {
  static const RobotModel robot(ModelPath());
  return robot;
}

TEST(ClosedLoop, TicksAt200HzOnTheFirstStepAtOrAfterEachTick) {
  Recorder rec;
  ClosedLoop loop(Robot(), LoopConfig{}, AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kNone, 0)),
                  ToPose(PaperTarget()), PaperJointsExact(Robot()), std::nullopt, 1);
  const RunResult r = loop.Run(60.0, &rec);
  ASSERT_EQ(r.status, RunStatus::kCompleted);
  EXPECT_EQ(r.steps, 60 * 1538);
  EXPECT_EQ(r.ticks, 60 * 200);
  ASSERT_EQ(rec.ticks.size(), 12000u);
  const double dt = 1.0 / 1538;
  for (std::size_t k = 0; k < rec.ticks.size(); ++k) {
    const double t_k = k / 200.0;
    ASSERT_GE(rec.ticks[k].t_s, t_k - 1e-12) << "tick " << k;
    ASSERT_LT(rec.ticks[k].t_s, t_k + dt) << "tick " << k;
    if (k > 0) {  // 1538 / 200 = 7.69: 7 or 8 steps apart, never drifting
      const long gap = std::lround((rec.ticks[k].t_s - rec.ticks[k - 1].t_s) / dt);
      ASSERT_TRUE(gap == 7 || gap == 8) << "tick " << k << " gap " << gap;
    }
  }
}

// The loop evaluates the F/T sensor only on the steps that read it (and its
// model skips the empty collision pass, its steps the fixed cameras' and
// lights' poses); every
// other step runs mj_step2 without its sensor stage. Replaying the loop's
// inputs with plain mj_step (sensors every step) from the same start must
// give the same state bit for bit, and the same sensor data at every tick.
TEST(ClosedLoop, EvaluatingTheSensorOnlyAtTicksLeavesThePhysicsAsMjStepHasIt) {
  struct Inputs : TickSink {
    int nu = 0, nbody = 0;
    std::vector<double> inputs, tick_sensor, step_sensor;
    std::vector<double> tick_t;
    void OnTick(const TickRecord& r) override { tick_t.push_back(r.t_s); }
    void OnStepInputs(const mjData* d) override {
      inputs.insert(inputs.end(), d->ctrl, d->ctrl + nu);
      inputs.insert(inputs.end(), d->xfrc_applied, d->xfrc_applied + 6 * nbody);
    }
    void OnState(double, const mjData* d) override { step_sensor.assign(d->sensordata, d->sensordata + 6); }
  };
  // Records the raw sensor data each tick read: OnState runs before OnTick.
  struct AtTicks : Inputs {
    void OnTick(const TickRecord& r) override {
      Inputs::OnTick(r);
      tick_sensor.insert(tick_sensor.end(), step_sensor.begin(), step_sensor.end());
    }
  };
  const mjModel* m = Robot().m();
  HandSegment stroke;
  stroke.motion = HandMotion::kStroke;
  stroke.direction_B = Vec3(0, 1, 0);
  stroke.amplitude_m = 0.05;
  stroke.speed_mps = 0.05;
  AtTicks rec;
  rec.nu = m->nu;
  rec.nbody = m->nbody;
  ClosedLoop loop(Robot(), LoopConfig{}, AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kAutonomous, 0)),
                  ToPose(PaperTarget()), PaperJointsExact(Robot()), PerfectHand({stroke}), 5);
  // Replayed on the model as shipped: MuJoCo's whole pipeline, sensors and
  // collision pass included (the loop's model skips a collision pass that
  // cannot find anything).
  ModelPtr shipped(mj_copyModel(nullptr, m));
  shipped->opt.disableflags = Robot().shipped_disableflags();
  ASSERT_NE(shipped->opt.disableflags, m->opt.disableflags);
  DataPtr d(mj_makeData(shipped.get()));
  mj_copyData(d.get(), shipped.get(), loop.data());
  const RunResult r = loop.Run(1.0, &rec);
  ASSERT_EQ(r.status, RunStatus::kCompleted);
  const std::size_t stride = m->nu + 6 * m->nbody;
  const long steps = static_cast<long>(rec.inputs.size() / stride);
  const long preroll = steps - r.steps;  // settle and tare: their inputs come first
  ASSERT_GT(preroll, 0);
  std::size_t next_tick = 0;
  for (long n = 0; n < steps; ++n) {
    const long run_step = n - preroll;
    // Before step run_step's mj_step, d holds the sensor data the loop's step read.
    if (next_tick < rec.tick_t.size() && run_step >= 0 &&
        std::lround(rec.tick_t[next_tick] * 1538) == run_step) {
      for (int i = 0; i < 6; ++i)
        ASSERT_EQ(d->sensordata[i], rec.tick_sensor[6 * next_tick + i]) << "tick " << next_tick << " axis " << i;
      ++next_tick;
    }
    std::memcpy(d->ctrl, rec.inputs.data() + n * stride, sizeof(double) * m->nu);
    std::memcpy(d->xfrc_applied, rec.inputs.data() + n * stride + m->nu, sizeof(double) * 6 * m->nbody);
    mj_step(shipped.get(), d.get());
  }
  EXPECT_EQ(next_tick, rec.tick_t.size());
  EXPECT_EQ(next_tick, 200u);
  for (int i = 0; i < m->nq; ++i) ASSERT_EQ(d->qpos[i], loop.data()->qpos[i]) << "qpos " << i;
  for (int i = 0; i < m->nv; ++i) ASSERT_EQ(d->qvel[i], loop.data()->qvel[i]) << "qvel " << i;
  // The loop skips mj_camlight (the scene's cameras and lights are fixed in
  // the world): what a renderer reads of them is still what mj_step computed.
  ASSERT_TRUE(Robot().camlight_static());
  ASSERT_GT(m->ncam, 0);
  ASSERT_GT(m->nlight, 0);
  for (int i = 0; i < 3 * m->ncam; ++i) ASSERT_EQ(d->cam_xpos[i], loop.data()->cam_xpos[i]) << "cam_xpos " << i;
  for (int i = 0; i < 9 * m->ncam; ++i) ASSERT_EQ(d->cam_xmat[i], loop.data()->cam_xmat[i]) << "cam_xmat " << i;
  for (int i = 0; i < 3 * m->nlight; ++i) {
    ASSERT_EQ(d->light_xpos[i], loop.data()->light_xpos[i]) << "light_xpos " << i;
    ASSERT_EQ(d->light_xdir[i], loop.data()->light_xdir[i]) << "light_xdir " << i;
  }
}

// A camera the arm carries (here on its tool) moves: the loop then keeps
// MuJoCo's whole mj_step1, and the camera's pose at the end is where the
// tool took it, what mj_camlight computes from the final state.
TEST(ClosedLoop, KeepsACarriedCamerasPoseCurrent) {
  const std::string tool = ::testing::TempDir() + "/camera_tool.xml";
  std::ofstream(tool) << "<mujoco><body name=\"cam_tool\" pos=\"0 0 0.130\">"
                         "<site name=\"tcp\" pos=\"0 0 0.05\"/>"
                         "<camera name=\"tool_cam\" pos=\"0 0 0.05\"/></body></mujoco>";
  const RobotModel robot(ModelPath(), tool);
  ASSERT_FALSE(robot.camlight_static());
  const mjModel* m = robot.m();
  const int cam = mj_name2id(m, mjOBJ_CAMERA, "tool_cam");
  ASSERT_GE(cam, 0);
  HandSegment stroke;
  stroke.motion = HandMotion::kStroke;
  stroke.direction_B = Vec3(0, 1, 0);
  stroke.amplitude_m = 0.05;
  stroke.speed_mps = 0.05;
  ClosedLoop loop(robot, LoopConfig{}, AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kNone, 0)),
                  ToPose(PaperTarget()), PaperJointsExact(robot), PerfectHand({stroke}), 5);
  const Vec3 start(loop.data()->cam_xpos[3 * cam], loop.data()->cam_xpos[3 * cam + 1], loop.data()->cam_xpos[3 * cam + 2]);
  ASSERT_EQ(loop.Run(1.0, nullptr).status, RunStatus::kCompleted);
  const Vec3 end(loop.data()->cam_xpos[3 * cam], loop.data()->cam_xpos[3 * cam + 1], loop.data()->cam_xpos[3 * cam + 2]);
  EXPECT_GT((end - start).norm(), 0.01);  // the stroke took it along
  // Where the final state puts it: the loop's is from its last mj_step1, one
  // step (under 0.1 mm at these speeds) before.
  DataPtr d(mj_makeData(m));
  mj_copyData(d.get(), m, loop.data());
  mj_kinematics(m, d.get());
  mj_camlight(m, d.get());
  const Vec3 now(d->cam_xpos[3 * cam], d->cam_xpos[3 * cam + 1], d->cam_xpos[3 * cam + 2]);
  EXPECT_LT((end - now).norm(), 1e-4);
}

// Noisy joint readings: the loop's errors are those of the measured pose, so
// a held arm shows the noise's mean norm over the fixture's constrained axes,
// while the arm itself barely answers it (k_V dt = 2.5 % of each tick's
// noise). Noise on the last joint alone (the flange's roll, about the tool
// axis through the TCP at the flange): a rotation about one axis, |e_Vr| =
// |n| with E|n| = s sqrt(2 / pi), and no displacement of the TCP.
TEST(ClosedLoop, NoisyJointReadingsAreWhatTheErrorsRead) {
  LoopConfig config;
  config.joint_noise_rad = VecJ::Zero(Robot().joints());
  config.joint_noise_rad[Robot().joints() - 1] = Deg(0.05);
  Recorder rec;
  ClosedLoop loop(Robot(), config, AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kAutonomous, 0)),
                  ToPose(PaperTarget()), PaperJointsExact(Robot()), std::nullopt, 3);
  ASSERT_EQ(loop.Run(10.0, &rec).status, RunStatus::kCompleted);
  double pos = 0, ori = 0;
  for (const TickRecord& t : rec.ticks) pos += t.error.pos_m, ori += t.error.ori_rad;
  pos /= rec.ticks.size();
  ori /= rec.ticks.size();
  EXPECT_NEAR(ori / Deg(0.05), std::sqrt(2 / kPi), 0.05);
  EXPECT_LT(pos, 0.002e-3);  // what the hold alone leaves, and no lever
  // The arm's true orientation: within a fraction of the noise of the target's.
  EXPECT_LT(RotationVector(Quat(TcpTransform(Robot(), loop.data()).R * PaperTarget().R.transpose())).norm(),
            0.3 * Deg(0.05));
  // The same arm exact: the errors are the hold's alone, orders below.
  Recorder exact;
  ClosedLoop quiet(Robot(), LoopConfig{}, AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kAutonomous, 0)),
                   ToPose(PaperTarget()), PaperJointsExact(Robot()), std::nullopt, 3);
  ASSERT_EQ(quiet.Run(10.0, &exact).status, RunStatus::kCompleted);
  double quiet_ori = 0;
  for (const TickRecord& t : exact.ticks) quiet_ori += t.error.ori_rad;
  EXPECT_LT(quiet_ori / exact.ticks.size(), 0.05 * ori);
}

// No hand, autonomous compensation: the arm holds the target.
TEST(ClosedLoop, HoldsItsPoseWithAutonomousCompensation) {
  Recorder rec;
  ClosedLoop loop(Robot(), LoopConfig{},
                  AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kAutonomous, 0)),
                  ToPose(PaperTarget()), PaperJointsExact(Robot()), std::nullopt, 2);
  const RunResult r = loop.Run(10.0, &rec);
  ASSERT_EQ(r.status, RunStatus::kCompleted);
  double worst_pos = 0, worst_ori = 0;
  for (const TickRecord& t : rec.ticks) {
    worst_pos = std::max(worst_pos, t.control.error.pos_m);
    worst_ori = std::max(worst_ori, t.control.error.ori_rad);
  }
  // The sensor noise (0.125 N through c_U = 0.005) and the servo are what move it.
  EXPECT_LT(worst_pos, 0.1e-3);
  EXPECT_LT(worst_ori, Deg(0.01));
  std::printf("hold, 10 s, autonomous: max |e_Vp| %.4f mm, max |e_Vr| %.5f deg\n", worst_pos * 1e3,
              worst_ori / Deg(1));
}

// The hand holds its grip still and pushes with F on top. At equilibrium the
// hand's total wrench vanishes: the grip sits at F/K from where the hand holds
// it, the orientation unchanged. With a hard y-line the TCP can only go along
// y, to F_y/K; with c_V = 1 it follows the whole force, to F/K.
TEST(ClosedLoop, PushMovesAlongAHardLineAndFollowsTheForceWithoutGuidance) {
  const Vec3 F(3, 8, -4);
  HandSegment push;
  push.motion = HandMotion::kPush;
  push.duration_s = 8;
  push.wrench_B = Stack(F, Vec3::Zero());
  const HandSpec hand = PerfectHand({push});
  const double K = hand.impedance.stiffness_N_per_m;
  for (double c_V : {0.0, 1.0}) {
    SCOPED_TRACE("c_V = " + std::to_string(c_V));
    Recorder rec;
    ClosedLoop loop(Robot(), LoopConfig{},
                    AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kNone, c_V)),
                    ToPose(PaperTarget()), PaperJointsExact(Robot()), hand, 3);
    const RunResult r = loop.Run(8.0, &rec);
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
    const Vec3 start = rec.ticks.front().tcp_B.p_B;
    const Vec3 moved = rec.ticks.back().tcp_B.p_B - start;
    const Vec3 expected = c_V == 0 ? Vec3(0, F.y() / K, 0) : Vec3(F / K);
    EXPECT_LT((moved - expected).norm(), 0.05 * (F / K).norm()) << "moved " << moved.transpose();
    double worst_off_line = 0;
    for (const TickRecord& t : rec.ticks) {
      const Vec3 d = t.tcp_B.p_B - start;
      worst_off_line = std::max(worst_off_line, std::hypot(d.x(), d.z()));
    }
    if (c_V == 0) {
      EXPECT_LT(worst_off_line, 0.5e-3) << "stays on the line";
    }
    std::printf("push c_V=%g: moved %.2f %.2f %.2f mm (expected %.2f %.2f %.2f), off-line max %.3f mm\n",
                c_V, 1e3 * moved.x(), 1e3 * moved.y(), 1e3 * moved.z(), 1e3 * expected.x(),
                1e3 * expected.y(), 1e3 * expected.z(), 1e3 * worst_off_line);
  }
}

// Tared at the start pose, the robot then turns the tool to other orientations
// on its own (autonomous compensation, no fixture): with nobody touching it,
// the compensated wrench stays near zero wherever the tool points.
TEST(ClosedLoop, TareAndGravityCompensationLeaveNearZeroAtEveryOrientation) {
  const Transform start = PaperTarget();
  const Vec3 axes[] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 0).normalized()};
  for (const Vec3& axis : axes) {
    Transform target = start;
    target.R = Eigen::AngleAxisd(Deg(40), axis).toRotationMatrix() * start.R;
    ControllerConfig c = Control(CompensationMode::kAutonomous, 0);
    Recorder rec;
    ClosedLoop loop(Robot(), LoopConfig{}, AdmittanceController(VirtualFixture({}), c),
                    ToPose(target), PaperJointsExact(Robot()), std::nullopt, 4);
    const RunResult r = loop.Run(5.0, &rec);
    ASSERT_EQ(r.status, RunStatus::kCompleted);
    ASSERT_LT(rec.ticks.back().control.error.ori_rad, Deg(0.1)) << "reached the new orientation";
    Vec6 mean = Vec6::Zero();
    int n = 0;
    for (const TickRecord& t : rec.ticks)
      if (t.t_s >= 4.0) mean += t.control.gamma_e_C, ++n;
    mean /= n;
    EXPECT_LT(mean.head<3>().norm(), 0.05) << "axis " << axis.transpose();
    EXPECT_LT(mean.tail<3>().norm(), 0.005) << "axis " << axis.transpose();
    std::printf("gravity compensation after 40 deg about (%.2f %.2f %.2f): |f| %.4f N, |tau| %.5f N m\n",
                axis.x(), axis.y(), axis.z(), mean.head<3>().norm(), mean.tail<3>().norm());
  }
}

// Without gravity compensation the same reorientation leaves the tool's
// weight in the wrench: the test above can fail.
TEST(ClosedLoop, WithoutGravityCompensationTheWeightShows) {
  Transform target = PaperTarget();
  target.R = Eigen::AngleAxisd(Deg(40), Vec3::UnitX()).toRotationMatrix() * target.R;
  LoopConfig config;
  config.sensor.gravity_compensation = false;
  Recorder rec;
  ClosedLoop loop(Robot(), config,
                  AdmittanceController(VirtualFixture({}), Control(CompensationMode::kAutonomous, 0)),
                  ToPose(target), PaperJointsExact(Robot()), std::nullopt, 4);
  ASSERT_EQ(loop.Run(5.0, &rec).status, RunStatus::kCompleted);
  // The weight 0.35 kg * 9.81 turned by 40 deg: |change| = 2 m g sin(20 deg) = 2.35 N.
  EXPECT_NEAR(rec.ticks.back().control.gamma_e_C.head<3>().norm(), 2 * 0.35 * 9.81 * std::sin(Deg(20)), 0.3);
}

TEST(ClosedLoop, NonFiniteSensorStopsTheMotionAndIsRecorded) {
  HandSegment stroke;
  stroke.motion = HandMotion::kStroke;
  stroke.amplitude_m = 0.1;
  stroke.speed_mps = 0.05;
  LoopConfig config;
  config.inject.sensor_nan_at_s = 1.0;
  Recorder rec;
  ClosedLoop loop(Robot(), config,
                  AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kAutonomous, 0)),
                  ToPose(PaperTarget()), PaperJointsExact(Robot()), PerfectHand({stroke}), 5);
  const RunResult r = loop.Run(5.0, &rec);
  EXPECT_EQ(r.status, RunStatus::kFault);
  EXPECT_EQ(r.fault, FaultKind::kNonFiniteSensor);
  EXPECT_NEAR(r.fault_time_s, 1.0, 1.0 / 1538);
  // Tick 200 is due on step 1538 (t = 1.0 s), the step the NaN arrives on; the
  // fault is caught before it. Ticks 0..199 are all there, and finite.
  EXPECT_EQ(r.ticks, 200);
  ASSERT_EQ(rec.ticks.size(), 200u);
  for (const TickRecord& t : rec.ticks) ASSERT_TRUE(t.control.twist_cmd_C.allFinite());
}

TEST(ClosedLoop, SimulationInstabilityStopsTheRun) {
  LoopConfig config;
  config.inject.qvel_nan_at_s = 0.5;
  Recorder rec;
  ClosedLoop loop(Robot(), config,
                  AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kNone, 0)),
                  ToPose(PaperTarget()), PaperJointsExact(Robot()), std::nullopt, 6);
  const RunResult r = loop.Run(2.0, &rec);
  EXPECT_EQ(r.status, RunStatus::kFault);
  EXPECT_EQ(r.fault, FaultKind::kSimulationUnstable);
  EXPECT_NEAR(r.fault_time_s, 0.5, 1.0 / 1538);
  EXPECT_EQ(rec.ticks.size(), 100u);  // 0 .. 0.495 s
}

TEST(ClosedLoop, InterruptEndsTheRunCleanly) {
  std::atomic<bool> stop{true};
  Recorder rec;
  ClosedLoop loop(Robot(), LoopConfig{},
                  AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kNone, 0)),
                  ToPose(PaperTarget()), PaperJointsExact(Robot()), std::nullopt, 7);
  const RunResult r = loop.Run(2.0, &rec, &stop);
  EXPECT_EQ(r.status, RunStatus::kInterrupted);
  EXPECT_EQ(r.ticks, 0);
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// The imperfect default hand strokes along the line, and pivots the pointer,
// under every law: the loop runs to the end without a fault, every logged
// number finite.
TEST(ClosedLoop, NeverProducesNaNUnderAnyLaw) {
  static const RobotModel pointer(testing::ModelPath(), testing::ToolPath("pointer"));
  for (CompensationMode mode : {CompensationMode::kNone, CompensationMode::kManual,
                                CompensationMode::kAutonomous, CompensationMode::kCombined}) {
    for (bool pivot : {false, true}) {
      SCOPED_TRACE(std::string(ToString(mode)) + (pivot ? " pivot" : " stroke"));
      const RobotModel& robot = pivot ? pointer : Robot();
      const Transform target = testing::PaperTarget();
      HandSpec hand;  // default imperfections
      HandSegment s;
      if (pivot) {
        s.motion = HandMotion::kRotate;
        s.axis_B = Vec3::UnitZ();
        s.angle_rad = 2 * kPi;
        s.angular_speed_radps = 1.0;
      } else {
        s.motion = HandMotion::kStroke;
        s.amplitude_m = 0.15;
        s.speed_mps = 0.08;
        s.count = 2;
      }
      DataPtr scratch = robot.MakeData();
      const IkResult ik = SolveIk(robot, target, testing::PaperJoints(), scratch.get());
      ASSERT_TRUE(ik.converged);
      s.pivot_B = target.p;
      hand.script = {s};
      const VirtualFixture fixture =
          pivot ? VirtualFixture({{UnitKind::kAngular, UnitFrame::kBase, Vec3::UnitZ(), "a1"}})
                : LineAlongBaseY();
      Recorder rec;
      ClosedLoop loop(robot, LoopConfig{}, AdmittanceController(fixture, Control(mode, 0)),
                      ToPose(target), ik.q, hand, 8);
      const RunResult r = loop.Run(6.0, &rec);
      ASSERT_EQ(r.status, RunStatus::kCompleted) << ToString(r.fault) << ": " << r.fault_detail;
      // models/pa10.xml sizes MuJoCo's stack by hand; keep a 10x margin.
      EXPECT_LT(loop.data()->maxuse_stack * 10, robot.m()->nstack);
      for (const TickRecord& t : rec.ticks) {
        ASSERT_TRUE(t.control.twist_law_C.allFinite() && t.control.error.e_C.allFinite() &&
                    t.tcp_B.p_B.allFinite() && t.tcp_B.q_B.coeffs().allFinite() && t.q.allFinite() &&
                    t.qdot_cmd.allFinite() && t.hand_wrench_B.allFinite())
            << "tick " << t.tick;
      }
    }
  }
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

TEST(CommandDelay, AStepCommandComesOutExactlyTheDelayLater) {
  for (int d : {0, 1, 11}) {
    CommandDelay delay(d, kPa10Joints);
    EXPECT_EQ(delay.steps(), d);
    VecJ step = VecJ::Zero(kPa10Joints);
    step[2] = 0.3;
    for (int n = 0; n < 40; ++n) {
      const VecJ out = delay.Push(n >= 5 ? step : VecJ::Zero(kPa10Joints));
      EXPECT_EQ(out[2], n >= 5 + d ? 0.3 : 0.0) << "delay " << d << ", step " << n;
    }
  }
  EXPECT_THROW(CommandDelay(-1, kPa10Joints), InvariantError);
}

// The servo's torques of every physics step of the run proper.
struct CtrlRecorder : TickSink {
  bool running = false;
  std::vector<VecJ> ctrl;
  void OnTick(const TickRecord&) override {}
  void OnState(double, const mjData*) override { running = true; }
  void OnStepInputs(const mjData* d) override {
    if (!running) return;
    VecJ u(kPa10Joints);
    for (int j = 0; j < kPa10Joints; ++j) u[j] = d->ctrl[j];
    ctrl.push_back(u);
  }
};

// Two runs alike but for the target, 10 mm apart, under autonomous
// compensation: their first ticks command different velocities. The servo
// torques stay bit-identical until that command reaches the servo: step 0
// without a delay, exactly step d with one.
TEST(ClosedLoop, ATicksCommandReachesTheServoExactlyTheDelayLater) {
  for (int d : {0, 5, 11}) {
    LoopConfig config;
    config.command_delay_steps = d;
    CtrlRecorder same, off;
    Transform target = PaperTarget();
    for (CtrlRecorder* rec : {&same, &off}) {
      ClosedLoop loop(Robot(), config,
                      AdmittanceController(LineAlongBaseY(), Control(CompensationMode::kAutonomous, 0)),
                      ToPose(target), PaperJointsExact(Robot()), std::nullopt, 4);
      ASSERT_EQ(loop.Run(0.05, rec).status, RunStatus::kCompleted);
      target.p.z() += 0.01;
    }
    ASSERT_EQ(same.ctrl.size(), off.ctrl.size());
    int first = -1;
    for (std::size_t n = 0; n < same.ctrl.size() && first < 0; ++n)
      if (same.ctrl[n] != off.ctrl[n]) first = static_cast<int>(n);
    EXPECT_EQ(first, d) << "delay " << d;
  }
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// The fixture holds the tool back: a hard line along x while the hand means
// to stroke 150 mm along y. The hand's force on the handle stays within its
// cap on every tick, where the open-loop hand reached 45 N.
TEST(ClosedLoop, AToolTheFixtureHoldsBackNeverFeelsMoreThanTheHandsCap) {
  HandSegment stroke;
  stroke.motion = HandMotion::kStroke;
  stroke.direction_B = Vec3::UnitY();
  stroke.amplitude_m = 0.15;
  stroke.speed_mps = 0.05;
  HandSpec hand = PerfectHand({stroke});
  hand.effort.max_force_N = 15;
  hand.effort.max_lead_m = 0.1;  // 30 N of spring: the cap binds first
  Recorder rec;
  ClosedLoop loop(Robot(), LoopConfig{},
                  AdmittanceController(VirtualFixture({{UnitKind::kLinear, UnitFrame::kBase, Vec3(1, 0, 0), "x"}}),
                                       Control(CompensationMode::kAutonomous, 0)),
                  ToPose(PaperTarget()), PaperJointsExact(Robot()), hand, 3);
  ASSERT_EQ(loop.Run(8.0, &rec).status, RunStatus::kCompleted);
  double peak = 0, moved = 0;
  for (const TickRecord& t : rec.ticks) {
    peak = std::max(peak, t.hand_wrench_B.head<3>().norm());
    moved = std::max(moved, std::abs(t.tcp_B.p_B.y() - PaperTarget().p.y()));
  }
  EXPECT_LE(peak, 15 + 1e-9);
  EXPECT_GT(peak, 14) << "the hand did push up to its cap";
  EXPECT_LT(moved, 1e-3) << "and the fixture held the tool";
}

}  // namespace
}  // namespace vfsim
