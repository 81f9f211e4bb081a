// control.law: a law registered by name runs in the loop, its parameters are
// declared through the scenario schema (defaults, bounds, file:line messages,
// documentation), and bad choices are refused naming the key.
#include "tools/scenario/law_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <nlohmann/json.hpp>

#include "controller/parameter_check.h"
#include "tests/tools/test_files.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/run_output.h"
#include "tools/scenario/scenario_schema.h"

namespace vfsim {
namespace {

// A law that moves the TCP along the base y axis at a set speed, whatever
// the hand does: simple enough that its effect is known without the program.
struct PushParams {
  double speed_mps = 0.01;
};

void Serialize(Archive* a, PushParams* p) {
  a->Number("speed_mps", &p->speed_mps, 0, 0.05, "m/s", "the TCP's speed along base y");
}

class PushAlongY final : public Controller {
 public:
  PushAlongY(const VirtualFixture& fixture, const ControllerConfig& config, const PushParams& p)
      : fixture_(fixture), speed_(p.speed_mps) {
    // What only the law knows: it must fit inside the common twist limit.
    if (p.speed_mps > config.limits.linear_mps)
      throw ParameterError("control.push_along_y.speed_mps", "above control.limits.linear_mps",
                           "at most the linear twist limit");
  }
  TickOutput Tick(const TickInput& in) override {
    TickOutput out;
    ProjectionPair P;
    if (!EvaluateFixture(fixture_, in.tcp, in.target, &P, &out.error)) out.faults |= kFaultDegenerateFixture;
    const Mat3 R_B_tcp = in.tcp.q_B.toRotationMatrix();
    out.twist_law_C = Stack(R_B_tcp.transpose() * Vec3(0, speed_, 0), Vec3::Zero());
    out.twist_cmd_C = out.faults ? Vec6::Zero() : out.twist_law_C;
    return out;
  }

 private:
  VirtualFixture fixture_;
  double speed_;
};

void Register() {
  static std::once_flag once;
  std::call_once(once, [] { RegisterLaw<PushParams, PushAlongY>("push_along_y", "moves the TCP along base y"); });
}



TEST(Laws, ThePapersAreBuiltInAndANameIsTakenOnce) {
  Register();
  ASSERT_NE(FindLaw("paper"), nullptr);
  EXPECT_EQ(Laws().front().name, "paper");
  EXPECT_THROW((RegisterLaw<PushParams, PushAlongY>("push_along_y", "again")), std::invalid_argument);
  EXPECT_THROW((RegisterLaw<PushParams, PushAlongY>("Bad Name", "")), std::invalid_argument);
}

TEST(Laws, AScenarioPicksALawAndItsParametersAreReadLikeAnyField) {
  Register();
  const Scenario s = LoadScenario(
      WriteTestFile("push.yaml", "control:\n  law: push_along_y\n  push_along_y: {speed_mps: 0.02}\nhand: {enabled: false}\n"),
      "", {});
  EXPECT_EQ(s.law_name, "push_along_y");
  EXPECT_EQ(s.resolved["control"]["law"].as<std::string>(), "push_along_y");
  EXPECT_EQ(s.resolved["control"]["push_along_y"]["speed_mps"].as<double>(), 0.02);
  // The default comes from the parameter struct.
  const Scenario d = LoadScenario(WriteTestFile("default.yaml", "control: {law: push_along_y}\n"), "", {});
  EXPECT_EQ(d.resolved["control"]["push_along_y"]["speed_mps"].as<double>(), PushParams{}.speed_mps);
  // The paper's law writes no block of its own.
  const Scenario p = LoadScenario(WriteTestFile("paper.yaml", "{}\n"), "", {});
  EXPECT_EQ(p.resolved["control"]["law"].as<std::string>(), "paper");
  EXPECT_FALSE(p.resolved["control"]["push_along_y"].IsDefined());
}

TEST(Laws, BadLawInputIsRefusedNamingFileLineAndKey) {
  Register();
  std::string f = WriteTestFile("range.yaml", "control:\n  law: push_along_y\n  push_along_y: {speed_mps: 5}\n");
  EXPECT_EQ(ScenarioRefusal(f), f + ":3: control.push_along_y.speed_mps: 5 is out of range (allowed: 0 .. 0.05 m/s)");
  f = WriteTestFile("unknown.yaml", "control:\n  law: nope\n");
  EXPECT_EQ(ScenarioRefusal(f), f + ":2: control.law: 'nope' is not one of the choices (allowed: paper, push_along_y)");
  f = WriteTestFile("other.yaml", "control:\n  push_along_y: {speed_mps: 0.01}\n");
  EXPECT_NE(ScenarioRefusal(f).find(f + ":2: control.push_along_y: parameters of law 'push_along_y', but control.law is 'paper'"),
            std::string::npos)
      << ScenarioRefusal(f);
  // The law's own check, mapped to the line of the key it names.
  f = WriteTestFile("limit.yaml", "control:\n  law: push_along_y\n  limits: {linear_mps: 0.01}\n  push_along_y:\n    speed_mps: 0.03\n");
  EXPECT_EQ(ScenarioRefusal(f), f + ":5: control.push_along_y.speed_mps: above control.limits.linear_mps (allowed: at most "
                            "the linear twist limit)");
}

TEST(Laws, ARegisteredLawIsDocumentedWithItsParameters) {
  Register();
  const std::string md = SchemaMarkdown(ScenarioSchema());
  EXPECT_NE(md.find("| `control.push_along_y.speed_mps` | 0.01 | m/s | 0 .. 0.05 | the TCP's speed along base y |"),
            std::string::npos);
  EXPECT_NE(md.find("`paper`, `push_along_y`"), std::string::npos);
}

// The law drives the arm: with nobody at the handle, the TCP moves along base
// y at the law's speed, less the servo's lag, and nowhere else.
TEST(Laws, ACustomLawRunsInTheClosedLoop) {
  Register();
  const Scenario s = LoadScenario(
      WriteTestFile("run.yaml", "duration_s: 2\ncontrol:\n  law: push_along_y\n  push_along_y: {speed_mps: 0.02}\n"
                        "hand: {enabled: false}\n"),
      "", {});
  struct Ticks : TickSink {
    std::vector<TickRecord> all;
    void OnTick(const TickRecord& r) override { all.push_back(r); }
  } ticks;
  ClosedLoop loop = MakeClosedLoop(s, *LoadRobot(s));
  const RunResult r = loop.Run(s.duration_s, &ticks);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
  ASSERT_EQ(ticks.all.size(), 400u);
  const Vec3 moved = ticks.all.back().tcp_B.p_B - ticks.all.front().tcp_B.p_B;
  const double t = ticks.all.back().t_s - ticks.all.front().t_s;
  // 0.02 m/s for ~2 s: 40 mm, short by the servo's lag (tens of ms: < 1.5 mm).
  EXPECT_NEAR(moved.y(), 0.02 * t, 1.5e-3) << moved.transpose();
  EXPECT_LT(std::hypot(moved.x(), moved.z()), 0.5e-3) << moved.transpose();
  // The run's errors are the fixture's, measured by the loop: with no units
  // it holds the target point, so the position error is the distance to it.
  // The law reports the same, so nothing is flagged.
  const TickRecord& last = ticks.all.back();
  EXPECT_NEAR(last.error.pos_m, (last.tcp_B.p_B - last.target_B.p_B).norm(), 1e-12);
  EXPECT_EQ(r.safety.law_error_reported_ticks, 400);
  EXPECT_EQ(r.safety.law_error_mismatch.count, 0);
}

// Laws that misbehave, each in one way, for the loop's own checks.
class Misbehaving final : public Controller {
 public:
  enum class Way { kLiesAboutItsError, kReportsNaN, kCommandsOneMetrePerSecond, kNonFiniteTwist, kThrows };
  explicit Misbehaving(Way way) : way_(way) {}
  TickOutput Tick(const TickInput& in) override {
    TickOutput out;
    const Mat3 R_B_tcp = in.tcp.q_B.toRotationMatrix();
    const double speed = way_ == Way::kCommandsOneMetrePerSecond ? 1.0 : 0.02;
    out.twist_law_C = out.twist_cmd_C = Stack(R_B_tcp.transpose() * Vec3(0, speed, 0), Vec3::Zero());
    if (way_ == Way::kLiesAboutItsError) out.error = DeviationError{};  // "no error", whatever it does
    if (way_ == Way::kReportsNaN) out.error.pos_m = out.error.ori_rad = std::nan("");
    if (way_ == Way::kNonFiniteTwist && in.t_s >= 0.5) out.twist_cmd_C[1] = std::nan("");
    if (way_ == Way::kThrows && in.t_s >= 0.5) throw std::runtime_error("out of cheese");
    return out;
  }

 private:
  Way way_;
};

struct Ticks : TickSink {
  std::vector<TickRecord> all;
  void OnTick(const TickRecord& r) override { all.push_back(r); }
};

RunOutcome RunMisbehaving(Misbehaving::Way way, Ticks* ticks, const std::string& extra = "") {
  const Scenario s = LoadScenario(
      WriteTestFile("misbehaving.yaml", "duration_s: 1\nhand: {enabled: false}\n" + extra), "", {});
  return RunInMemory(s, *LoadRobot(s), nullptr, ticks, std::make_unique<Misbehaving>(way));
}

// A law that says it holds the target while it drifts 20 mm/s away is
// measured as drifting, and its report is flagged, not used.
TEST(Laws, ALawThatReportsNoErrorWhileItDriftsIsMeasuredAndFlagged) {
  Ticks ticks;
  const RunOutcome out =
      RunMisbehaving(Misbehaving::Way::kLiesAboutItsError, &ticks, "fixture: {bound: {pos_mm: 5}}\n");
  const RunResult& r = out.result;
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
  const TickRecord& last = ticks.all.back();
  EXPECT_EQ(last.control.error.pos_m, 0.0);  // what it said
  EXPECT_NEAR(last.error.pos_m, (last.tcp_B.p_B - last.target_B.p_B).norm(), 1e-12);
  EXPECT_GT(last.error.pos_m, 0.015);  // ~20 mm after 1 s, less the servo's lag
  EXPECT_EQ(r.safety.law_error_reported_ticks, 200);
  // Every tick but the first few (the arm still at the target within 1 um).
  EXPECT_GT(r.safety.law_error_mismatch.count, 190);
  EXPECT_LT(r.safety.law_error_mismatch.first_s, 0.05);
  EXPECT_GT(r.safety.max_law_error_gap_pos_m, 0.015);
  // The run's numbers are the measured ones; 5 mm is passed after ~0.25 s.
  EXPECT_GT(out.metrics.mean_pos_mm(), 5.0);
  EXPECT_GT(r.safety.fixture_violation.count, 100);
  const std::string note = RunNote(r, LoopConfig{});
  EXPECT_NE(note.find("LAW ERROR MISMATCH"), std::string::npos) << note;
  EXPECT_NE(note.find("FIXTURE BOUND EXCEEDED"), std::string::npos) << note;
}

// A law that reports a NaN error has reported one, and it differs from every
// measured error: a mismatch on every tick, never "not reported". A law that
// leaves the error alone has reported nothing.
TEST(Laws, ALawThatReportsANaNErrorIsAMismatchNotSilence) {
  Ticks ticks;
  const RunResult r = RunMisbehaving(Misbehaving::Way::kReportsNaN, &ticks).result;
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
  EXPECT_EQ(r.safety.law_error_reported_ticks, 200);
  EXPECT_EQ(r.safety.law_error_mismatch.count, 200);
  EXPECT_NE(RunNote(r, LoopConfig{}).find("LAW ERROR MISMATCH"), std::string::npos);
  Ticks quiet;
  const RunResult silent = RunMisbehaving(Misbehaving::Way::kCommandsOneMetrePerSecond, &quiet).result;
  EXPECT_EQ(silent.safety.law_error_reported_ticks, 0);
  EXPECT_EQ(silent.safety.law_error_mismatch.count, 0);
}

// A boundary only watched (enforce: false) lets a law that ignores it go
// through; the summary says which boundary, when, and how deep: 20 mm/s from
// y = 0 past a wall at y = 5 mm.
TEST(Laws, TheSummaryRecordsEachBoundarysContacts) {
  Ticks ticks;
  const std::string boundaries =
      "fixture:\n  boundaries:\n"
      "    - {shape: half_space, side: keep_out, point_mm: [0, 5, 0], normal: [0, 1, 0], enforce: false}\n"
      "    - {shape: sphere, side: keep_in, point_mm: [621, 0, 548], radius_mm: 100}\n";
  const RunOutcome out = RunMisbehaving(Misbehaving::Way::kLiesAboutItsError, &ticks, boundaries);
  const SafetyRecord& sf = out.result.safety;
  ASSERT_EQ(sf.boundaries.size(), 2u);
  const double moved = ticks.all.back().tcp_B.p_B.y() - ticks.all.front().tcp_B.p_B.y();
  EXPECT_GT(sf.boundaries[0].contact.count, 100);
  EXPECT_NEAR(sf.boundaries[0].contact.first_s, 0.25, 0.05);  // 5 mm at 20 mm/s, plus the servo's lag
  EXPECT_NEAR(sf.boundaries[0].deepest_m, moved - 0.005, 1e-4);
  EXPECT_EQ(sf.boundaries[1].contact.count, 0);  // never left the 100 mm ball
  EXPECT_EQ(sf.boundaries[1].contact.first_s, -1);
  EXPECT_NEAR(sf.boundaries[1].closest_m, 0.1 - moved, 1e-4);
  const Scenario s = LoadScenario(
      WriteTestFile("misbehaving.yaml", "duration_s: 1\nhand: {enabled: false}\n" + boundaries), "", {});
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(s, *LoadRobot(s), out.result, out.metrics));
  const nlohmann::json& wall = j["safety"]["boundaries"][0];
  EXPECT_EQ(wall["shape"], "half_space");
  EXPECT_EQ(wall["side"], "keep_out");
  EXPECT_EQ(wall["contact_ticks"], sf.boundaries[0].contact.count);
  EXPECT_NEAR(wall["deepest_mm"].get<double>(), (moved - 0.005) * 1e3, 0.1);
}

// The same law, the wall enforced: the loop holds every law to the fixture's
// boundaries, so the law that commands 20 mm/s into it is stopped at it, past
// it by no more than the servo's lag at the influence's last millimetre.
TEST(Laws, TheLoopHoldsALawThatIgnoresABoundaryOutOfIt) {
  Ticks ticks;
  const RunOutcome out = RunMisbehaving(
      Misbehaving::Way::kLiesAboutItsError, &ticks,
      "fixture:\n  boundaries:\n"
      "    - {shape: half_space, side: keep_out, point_mm: [0, 5, 0], normal: [0, 1, 0], influence_mm: 2}\n");
  const SafetyRecord& sf = out.result.safety;
  ASSERT_EQ(sf.boundaries.size(), 1u);
  const double moved = ticks.all.back().tcp_B.p_B.y() - ticks.all.front().tcp_B.p_B.y();
  EXPECT_GT(moved, 0.004);  // it went to the wall...
  EXPECT_LT(sf.boundaries[0].deepest_m, 2e-4);  // ...and not through it (the watched run: 15 mm)
  EXPECT_LT(moved, 0.0052);
}

// A hand whose stroke the fixture blocks waits for the tool: its script's
// clock stalls, and a run shorter than the script is said to be so.
TEST(Laws, TheSummaryLineFlagsAStalledOrUnfinishedHandScript) {
  const auto run = [](const std::string& extra) {
    const Scenario s = LoadScenario(
        WriteTestFile("stall.yaml",
                      "fixture:\n  units: [{kind: linear, frame: base, direction: [0, 1, 0]}]\n"
                      "control: {mode: none, c_V: 0}\n" + extra),
        "", {});
    const RunResult r = RunInMemory(s, *LoadRobot(s)).result;
    return std::pair{r, RunNote(r, s.loop)};
  };
  // Across the line (x), 200 mm at 0.1 m/s (6.3 s) in 8 s: the fixture holds
  // the tool, the hand's clock stops once it leads by its 0.1 m.
  const auto [blocked, blocked_note] =
      run("duration_s: 8\nhand:\n  script: [{stroke: {direction: [1, 0, 0], amplitude_mm: 200, speed_mps: 0.1}}]\n");
  ASSERT_EQ(blocked.status, RunStatus::kCompleted) << blocked.fault_detail;
  EXPECT_FALSE(blocked.hand_script_finished());
  EXPECT_TRUE(blocked.hand_script_stalled()) << blocked.sim_time_s << " " << blocked.hand_script_s << " of " << blocked.hand_script_length_s;
  EXPECT_NE(blocked_note.find("HAND SCRIPT STALLED at"), std::string::npos) << blocked_note;
  // Along it, a 20 s script in a 3 s run: not stalled, but unfinished.
  const auto [short_run, short_note] =
      run("duration_s: 3\nhand:\n  script: [{hold: {duration_s: 20}}]\n");
  EXPECT_FALSE(short_run.hand_script_stalled());
  EXPECT_TRUE(short_run.duration_shorter_than_script());
  EXPECT_NE(short_note.find("duration_s 3 s is shorter than the hand script (20.0 s)"), std::string::npos)
      << short_note;
  EXPECT_EQ(short_note.find("STALLED"), std::string::npos) << short_note;
}

// loop.stop_after_script_s: the run lasts the hand's whole motion and then the
// hold, whatever its clock did on the way, duration_s only capping it.
TEST(Laws, ARunCanLastItsHandsWholeMotionThenAHold) {
  const auto run = [](const std::string& hand, double stop_after_s, double duration_s) {
    const Scenario s = LoadScenario(
        WriteTestFile("whole.yaml",
                      "fixture:\n  units: [{kind: linear, frame: base, direction: [0, 1, 0]}]\n"
                      "control: {mode: autonomous, c_V: 0}\nduration_s: " + ShortestDecimal(duration_s) +
                      "\nloop: {stop_after_script_s: " + ShortestDecimal(stop_after_s) + "}\nhand:\n" + hand),
        "", {});
    return RunInMemory(s, *LoadRobot(s)).result;
  };
  // A 40 mm stroke along the line at 0.04 m/s: 3.14 s of script, then 0.5 s.
  const std::string stroke = "  script: [{stroke: {direction: [0, 1, 0], amplitude_mm: 40, speed_mps: 0.04}}]\n";
  const RunResult free = run(stroke, 0.5, 30);
  ASSERT_EQ(free.status, RunStatus::kCompleted) << free.fault_detail;
  EXPECT_TRUE(free.hand_script_finished());
  EXPECT_NEAR(free.sim_time_s, free.hand_script_length_s + 0.5, 0.3) << "the run did not end at the hold's end";
  // The same hand with a soft grip and a short lead cannot push the tool at
  // its pace (at most 3 N of spring, 150 N/m over 20 mm, against the 8 N the
  // admittance asks for the stroke's 40 mm/s): its clock waits, and the run
  // waits with it.
  const std::string soft =
      stroke + "  impedance: {stiffness_N_per_m: 150}\n  effort: {max_lead_mm: 20}\n";
  const RunResult slow = run(soft, 0.5, 60);
  ASSERT_EQ(slow.status, RunStatus::kCompleted) << slow.fault_detail;
  EXPECT_TRUE(slow.hand_script_finished()) << slow.hand_script_s << " of " << slow.hand_script_length_s;
  EXPECT_GT(slow.sim_time_s, 1.5 * (slow.hand_script_length_s + 0.5)) << "the hand never waited";
  EXPECT_LT(slow.sim_time_s, 60) << "the run did not end after the motion";
  // Without it, the same hand in a run of the script's length ends unfinished.
  const RunResult cut = run(soft, -1, free.sim_time_s);
  EXPECT_FALSE(cut.hand_script_finished());
}

// The scenario's twist limit (0.05 m/s by default) holds under any law.
TEST(Laws, TheSafetyNetHoldsALawThatCommandsOneMetrePerSecond) {
  Ticks ticks;
  const RunResult r = RunMisbehaving(Misbehaving::Way::kCommandsOneMetrePerSecond, &ticks).result;
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
  EXPECT_EQ(r.safety.net_limited.count, 200);
  EXPECT_EQ(r.safety.net_limited.first_s, 0.0);
  const Scenario s = LoadScenario(WriteTestFile("defaults.yaml", "{}\n"), "", {});
  const double limit = s.control.limits.linear_mps;
  for (const TickRecord& t : ticks.all) {
    EXPECT_TRUE(t.net_limited);
    EXPECT_LE(t.twist_cmd_B.head<3>().norm(), limit * (1 + 1e-9));
  }
  // Measured (J qdot), with the servo's overshoot: well under 1 m/s.
  EXPECT_LT(r.safety.max_tcp_speed_mps, limit * 1.2);
  const Vec3 moved = ticks.all.back().tcp_B.p_B - ticks.all.front().tcp_B.p_B;
  EXPECT_LT(moved.norm(), limit * 1.0 * 1.05);
  EXPECT_NE(RunNote(r, LoopConfig{}).find("LIMITED BY THE SAFETY NET"), std::string::npos);
}

// A NaN in the law's twist, or an exception out of it, is the law's fault:
// named so, at its time, the motion stopped and the ticks before it kept.
TEST(Laws, ALawsNonFiniteTwistOrExceptionIsTheLawsFault) {
  for (const auto& [way, detail] :
       {std::pair{Misbehaving::Way::kNonFiniteTwist, std::string("non-finite twist at t = 0.500 s")},
        std::pair{Misbehaving::Way::kThrows, std::string("the law threw at t = 0.500 s: out of cheese")}}) {
    Ticks ticks;
    const RunResult r = RunMisbehaving(way, &ticks).result;
    EXPECT_EQ(r.status, RunStatus::kFault);
    EXPECT_EQ(r.fault, FaultKind::kController);
    EXPECT_STREQ(ToString(r.fault), "law_fault");
    EXPECT_EQ(r.fault_detail, detail);
    EXPECT_NEAR(r.fault_time_s, 0.5, 1e-9);
    ASSERT_GE(ticks.all.size(), 100u);
    EXPECT_GE(r.stop_max_joint_speed_radps, 0);  // the stop phase ran
    EXPECT_LT(r.stop_final_joint_speed_radps, 1e-3);
  }
}

}  // namespace
}  // namespace vfsim
