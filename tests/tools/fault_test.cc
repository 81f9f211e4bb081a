// Faults injected during a run (issue: nothing crashes, nothing is lost):
// each ends with the arm stopped or held, the fault or the safety event named
// in summary.json, and every tick up to it in ticks.csv. Release speed; label
// 'fault'.
#include <gtest/gtest.h>

#include "tests/source_tree.h"

#include "tools/scenario/schema.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tools/experiment/experiment.h"
#include "tools/experiment/run_output.h"

namespace vfsim {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  RunOutcome run;
  nlohmann::json summary;
  std::map<std::string, std::vector<double>> ticks;
  Scenario scenario;
};

Outcome RunFault(const std::string& name, const std::string& yaml) {
  const std::string dir = ::testing::TempDir() + "/vfsim_fault_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = dir + "/scenario_in.yaml";
  std::ofstream(file) << yaml;
  Outcome o;
  o.scenario = LoadScenario(file, "", {});
  const auto robot = LoadRobot(o.scenario);
  o.run = RunScenario(o.scenario, *robot, dir + "/out", nullptr);
  o.summary = nlohmann::json::parse(std::ifstream(dir + "/out/summary.json"));
  o.ticks = ReadTicks(dir + "/out/ticks.csv");
  return o;
}

double Max(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// The stop after a fault: the arm ends still, the hand let go.
void ExpectStopped(const Outcome& o) {
  ASSERT_TRUE(o.summary["fault"].contains("stop")) << o.summary.dump(2);
  EXPECT_LT(o.summary["fault"]["stop"]["final_joint_speed_radps"].get<double>(), 1e-3);
}

const char* kShort =
    "duration_s: 3\n"
    "control: {mode: autonomous}\n"
    "hand:\n"
    "  script:\n"
    "    - stroke: {amplitude_mm: 60, speed_mps: 0.05}\n";

TEST(Faults, NonFiniteSensorStopsTheRunAndKeepsEveryTickBeforeIt) {
  const Outcome o = RunFault("nan", std::string(kShort) + "faults: {sensor_nan_at_s: 1.2}\n");
  EXPECT_EQ(o.summary["status"], "fault");
  EXPECT_EQ(o.summary["fault"]["kind"], "non_finite_sensor");
  EXPECT_NEAR(o.summary["fault"]["t_s"].get<double>(), 1.2, 1e-3);
  // Ticks at 0, 5 ms, ... up to the last one before 1.2 s: 240 rows.
  EXPECT_EQ(o.ticks.at("t").size(), 240u);
  EXPECT_EQ(o.summary["ticks"], 240);
  ExpectStopped(o);
}

TEST(Faults, SaturatedSensorIsAnOverloadAndStops) {
  const Outcome o = RunFault("saturate", std::string(kShort) + "faults: {sensor_saturate_at_s: 0.8}\n");
  EXPECT_EQ(o.summary["fault"]["kind"], "sensor_overload");
  EXPECT_NEAR(o.summary["fault"]["t_s"].get<double>(), 0.8, 1e-3);
  EXPECT_EQ(o.ticks.at("t").size(), 160u);
  ExpectStopped(o);
}

TEST(Faults, AHandPushingFarBeyondTheSensorRangeStopsTheArm) {
  // 600 N down, twice the Mini45's 290 N.
  const Outcome o = RunFault("push",
                        "duration_s: 3\ncontrol: {mode: autonomous}\nhand:\n  script:\n"
                        "    - hold: {duration_s: 0.5}\n    - push: {duration_s: 2, force_N: [0, 0, -600]}\n");
  EXPECT_EQ(o.summary["fault"]["kind"], "sensor_overload");
  const double t = o.summary["fault"]["t_s"].get<double>();
  EXPECT_GE(t, 0.5);
  // The tick's mean reads the sensor at every physics step: the overload is
  // seen on the step after the push reaches the handle (mj_step2 computes the
  // sensor), within two 1538 Hz steps of 0.5 s, and every tick before that
  // step is logged: tick k runs on the first step n with 200 n >= 1538 k.
  EXPECT_LE(t, 0.5 + 2.0 / 1538 + 1e-9);
  const long n_fault = std::lround(t * 1538);
  long before = 0;
  for (long k = 0; (k * 1538 + 199) / 200 < n_fault; ++k) ++before;
  EXPECT_EQ(o.ticks.at("t").size(), static_cast<std::size_t>(before));
  ExpectStopped(o);
}

TEST(Faults, ATargetJumpUnderAutonomousCompensationIsHeldToTheTwistLimit) {
  const Outcome o = RunFault("jump_auto",
                        "duration_s: 2.5\ncontrol: {mode: autonomous}\n"
                        "faults: {target_jump_at_s: 0.5, target_jump_mm: [0, 0, 100]}\n");
  EXPECT_EQ(o.summary["status"], "completed");
  EXPECT_NEAR(o.summary["safety"]["target_jump_t_s"].get<double>(), 0.5, 1e-9);
  EXPECT_GT(o.summary["safety"]["twist_limited"]["ticks"].get<long>(), 100);
  // The arm goes to the new target no faster than the twist limit (0.1 m/s),
  // give or take the servo's overshoot: no lurch.
  const double limit = o.scenario.control.limits.linear_mps;
  EXPECT_LT(o.summary["safety"]["max_tcp_speed_mps"].get<double>(), 1.15 * limit);
  // 100 mm at <= 0.1 m/s takes >= 1 s: half a second after the jump the TCP
  // is still far from the new target.
  const std::vector<double>& t = o.ticks.at("t");
  const std::vector<double>& err = o.ticks.at("err_pos_mm");
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 1.0 && t[i] < 1.005) {
      EXPECT_GT(err[i], 40);
    }
}

TEST(Faults, ATargetJumpUnderTheCombinationHandsOverToManualAndTheArmStays) {
  const Outcome o = RunFault("jump_combined",
                        "duration_s: 2.5\ncontrol: {mode: combined}\n"
                        "faults: {target_jump_at_s: 0.5, target_jump_mm: [0, 0, 100]}\n");
  EXPECT_EQ(o.summary["status"], "completed");
  // Sec. 6: past the threshold the robot does not pull itself toward the
  // target; with nobody pushing, it stays where it is, but for the creep of
  // the admittance on the sensor's residual (~0.02 N x c_U = 0.1 mm/s): under
  // 1 mm in the 2 s after the jump, where autonomous compensation covers 100.
  EXPECT_LT(o.summary["safety"]["max_tcp_speed_mps"].get<double>(), 1e-3);
  const std::vector<double>& t = o.ticks.at("t");
  const std::vector<double>& z = o.ticks.at("p_tcp_z");
  double z_at_jump = NAN;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::isnan(z_at_jump) && t[i] >= 0.5) z_at_jump = z[i];
    if (t[i] >= 0.5) {
      EXPECT_NEAR(z[i], z_at_jump, 1e-3);
    }
  }
}

// Sec. 6's promise, with the default sensor and dead-band: under manual
// compensation, or the combination (which starts in manual and, 100 mm off,
// stays there), nobody pushing, a target far away, and a fixture that does
// not contain the TCP, the robot waits. Eq. (17) as written passes every
// noise sample that points at the fixture and drops the others; the ratchet
// moved the TCP 8.3 mm in 20 s here before the dead-band.
TEST(Faults, AFarTargetUnderManualOrCombinedWithNobodyPushingMovesTheTcpUnderATenthOfAMm) {
  for (const char* mode : {"manual", "combined"})
    for (const char* coupling : {"coupled", "per_block"}) {
      const Outcome o = RunFault(std::string("creep_") + mode + "_" + coupling,
                                 std::string("duration_s: 20\n"
                                             "target: {p_mm: [621, 100, 548], rpy_deg: [-90, 0, -90]}\n"
                                             "start: {tcp: {p_mm: [621, 0, 548], rpy_deg: [-90, 0, -90]}}\n"
                                             "fixture: {units: [{kind: linear, frame: base, direction: [1, 0, 0]}]}\n"
                                             "hand: {enabled: false}\n"
                                             "control: {mode: ") + mode + ", manual_coupling: " + coupling + "}\n");
      ASSERT_EQ(o.summary["status"], "completed");
      ASSERT_NEAR(o.ticks.at("err_pos_mm").front(), 100, 0.5) << "the fixture is 100 mm away";
      const auto at = [&](std::size_t i) {
        return Vec3(o.ticks.at("p_tcp_x")[i], o.ticks.at("p_tcp_y")[i], o.ticks.at("p_tcp_z")[i]);
      };
      const std::size_t last = o.ticks.at("t").size() - 1;
      EXPECT_NEAR(o.ticks.at("t")[last], 20, 0.01);
      double moved = 0;
      for (std::size_t i = 0; i <= last; ++i) moved = std::max(moved, (at(i) - at(0)).norm());
      EXPECT_LT(moved, 0.1e-3) << mode << ", " << coupling;
      std::printf("creep, %s, %s: the TCP moved at most %.4f mm in 20 s\n", mode, coupling, moved * 1e3);
    }
}

// A fixture whose error passes its bound is an event: counted with its first
// time and peak, never a clean run; with stop_on_violation, a fault stop.
TEST(Faults, AFixtureErrorPastItsBoundIsRecordedAndCanStopTheRun) {
  const std::string far =
      "duration_s: 2\n"
      "target: {p_mm: [621, 0, 563], rpy_deg: [-90, 0, -90]}\n"
      "start: {tcp: {p_mm: [621, 0, 548], rpy_deg: [-90, 0, -90]}}\n"
      "fixture:\n  units: [{kind: linear, frame: base, direction: [0, 1, 0]}]\n"
      "control: {mode: autonomous}\nhand: {enabled: false}\n";
  // 15 mm off a 10 mm bound at the start; autonomous compensation brings it
  // in (k_V = 5/s: below 10 mm after ln(1.5) / 5 = 0.08 s).
  const Outcome o = RunFault("bound", far);
  EXPECT_EQ(o.summary["status"], "completed");
  const auto& v = o.summary["safety"]["fixture_violation"];
  EXPECT_EQ(v["first_t_s"].get<double>(), 0.0);
  EXPECT_NEAR(v["peak_pos_mm"].get<double>(), 15, 0.01);
  EXPECT_EQ(v["bound_pos_mm"].get<double>(), 10);
  const long ticks = v["ticks"].get<long>();
  EXPECT_GE(ticks, 16);  // 0.08 s at 200 Hz, and the servo's lag
  EXPECT_LE(ticks, 40);
  EXPECT_NE(RunNote(o.run.result, o.scenario.loop).find("FIXTURE BOUND EXCEEDED"), std::string::npos);
  // A bound it keeps: a clean run, and a clean summary line.
  const Outcome clean =
      RunFault("bound_clean", std::string(far).replace(far.find("fixture:\n"), 9, "fixture:\n  bound: {pos_mm: 20}\n"));
  EXPECT_EQ(clean.summary["safety"]["fixture_violation"]["ticks"].get<long>(), 0);
  EXPECT_EQ(RunNote(clean.run.result, clean.scenario.loop), "");
  // Stop on it: a fault at the first tick past the bound, the arm stopped.
  const Outcome stop = RunFault("bound_stop", std::string(far).replace(far.find("fixture:\n"), 9,
                                                                       "fixture:\n  stop_on_violation: true\n"));
  EXPECT_EQ(stop.summary["status"], "fault");
  EXPECT_EQ(stop.summary["fault"]["kind"], "fixture_violation");
  EXPECT_EQ(stop.ticks.at("t").size(), 1u) << "the tick that crossed it is logged";
  ExpectStopped(stop);
  // summary.json's reader (sweeps, --resume, merge) reads what its writer wrote.
  const SummaryDigest read = ReadSummary(::testing::TempDir() + "/vfsim_fault_bound_stop/out/summary.json");
  EXPECT_EQ(read.status, RunStatus::kFault);
  EXPECT_EQ(read.flag("fixture_violation_ticks"), stop.summary["safety"]["fixture_violation"]["ticks"].get<long>());
  EXPECT_EQ(read.flag("fixture_violation_ticks"), 1);
  EXPECT_EQ(read.max_pos_mm, stop.summary["metrics"]["err_pos_mm"]["max"].get<double>());
  const SummaryDigest ok = ReadSummary(::testing::TempDir() + "/vfsim_fault_bound/out/summary.json");
  EXPECT_EQ(ok.status, RunStatus::kCompleted);
  EXPECT_EQ(ok.flag("fixture_violation_ticks"), ticks);
  EXPECT_NEAR(ok.max_pos_mm, 15, 0.01);
}

// A summary vfsim did not write (a status it does not know, a key missing) is
// refused naming the file, not read as zeros.
TEST(Summary, ASummaryVfsimDidNotWriteIsRefusedNamingTheFile) {
  const Outcome o = RunFault("summary", "duration_s: 0.2\nhand: {enabled: false}\n");
  const std::string text = o.summary.dump();
  EXPECT_EQ(ParseSummary(text, "a.json").status, RunStatus::kCompleted);
  std::string unknown = text;
  unknown.replace(unknown.find("\"completed\""), 11, "\"finished\"");
  try {
    ParseSummary(unknown, "a.json");
    ADD_FAILURE() << "an unknown status was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.json:1: status: 'finished' is not one of the choices (allowed: completed"),
              std::string::npos)
        << e.what();
  }
  // Read through its declaration: a key it lacks is refused with its line, as in a scenario.
  std::string extra = o.summary.dump(2);
  extra.replace(0, 1, "{\n  \"surprise\": 1,");
  try {
    ParseSummary(extra, "c.json");
    ADD_FAILURE() << "an unknown key was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.json:2: surprise: unknown key"), std::string::npos) << e.what();
  }
  std::string nested = o.summary.dump(2);
  nested.replace(nested.find("\"err_pos_first_mm\""), 18, "\"err_pos_frist_mm\"");
  try {
    ParseSummary(nested, "d.json");
    ADD_FAILURE() << "a misspelt nested key was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.err_pos_frist_mm: unknown key"), std::string::npos) << e.what();
  }
  std::string missing = text;
  missing.replace(missing.find("\"metrics\""), 9, "\"metricz\"");
  EXPECT_THROW(ParseSummary(missing, "b.json"), InputError);
  EXPECT_THROW(ReadSummary(::testing::TempDir() + "/no such folder/summary.json"), InputError);
}

// What SummaryJson writes is what summary.json's declaration has: every key
// of every committed result's summary, and of runs that write its optional
// parts (a fault with its stop, boundaries, a moving target), is declared
// (lists through their element; a value the declaration gives as a shape is
// a leaf).
void ExpectDeclared(const nlohmann::json& j, const FieldDoc& doc, const std::string& path, const std::string& file) {
  if (doc.kind == FieldDoc::Kind::kExternal || !j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const FieldDoc* f = nullptr;
    for (const FieldDoc& c : doc.children)
      if (c.key == it.key()) f = &c;
    ASSERT_NE(f, nullptr) << file << " has " << path + it.key() << ", which summary.json's declaration lacks";
    if (f->kind == FieldDoc::Kind::kList) {
      for (const nlohmann::json& e : it.value()) ExpectDeclared(e, f->children[0], path + it.key() + "[i].", file);
    } else {
      ExpectDeclared(it.value(), *f, path + it.key() + ".", file);
    }
  }
}

TEST(Summary, WhatTheWriterWritesIsDeclaredAndReadsBack) {
  const FieldDoc doc = SummarySchema();
  int read = 0;
  for (const auto& e : fs::recursive_directory_iterator(vfsim::testing::SourceTree() + "/results")) {
    if (e.path().filename() != "summary.json") continue;
    std::ifstream in(e.path());
    ExpectDeclared(nlohmann::json::parse(in), doc, "", e.path().string());
    EXPECT_NO_THROW(ReadSummary(e.path().string())) << e.path();
    ++read;
  }
  EXPECT_GT(read, 90) << "the committed results' summaries were not found";
  const Outcome fault = RunFault("declared_fault", std::string(kShort) + "faults: {sensor_nan_at_s: 1.2}\n");
  ASSERT_TRUE(fault.summary["fault"].contains("stop"));
  ExpectDeclared(fault.summary, doc, "", "a fault's summary");
  for (const char* example : {"boundary.yaml", "moving_pivot.yaml"}) {
    const std::string dir = ::testing::TempDir() + "/vfsim_declared_" + example;
    fs::remove_all(dir);
    const Scenario s = LoadScenario(vfsim::testing::SourceTree() + "/scenarios/examples/" + example, "", {"duration_s=1"});
    const auto robot = LoadRobot(s);
    RunScenario(s, *robot, dir, nullptr);
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
    ExpectDeclared(j, doc, "", example);
    EXPECT_NO_THROW(ReadSummary(dir + "/summary.json")) << example;
  }
}

// Compensation keeps priority under the limits. A remote centre (three
// angular units, no linear one), autonomous, a hand turning the pointer at
// 45 deg/s against the 0.5 rad/s limit with c_U_angular 1.0 (its torque alone
// then asks for more than the limit): the hand's part has no linear
// component here (hard guidance), so the commanded linear twist is k_V e_Vp
// whole on every tick, limited or not, until that alone reaches 0.1 m/s.
// Scaling the whole twist, as before, cut it at 1524 of 1600 limited ticks.
TEST(Faults, ARemoteCentreKeepsItsCompensationWholeWhileTheHandIsLimited) {
  const Outcome o = RunFault("rcm",
                             "duration_s: 8\nrobot: {model: pa10.xml, tool: pointer}\n"
                             "target: {p_mm: [500, 0, 300], rpy_deg: [0, 135, 0]}\n"
                             "start:\n  tcp: {p_mm: [500, 0, 300], rpy_deg: [0, 135, 0]}\n"
                             "  ik_seed_deg: [0, -28, 137, 180, -26, 180]\n"
                             "fixture:\n  units:\n    - {kind: angular, frame: base, direction: [1, 0, 0]}\n"
                             "    - {kind: angular, frame: base, direction: [0, 1, 0]}\n"
                             "    - {kind: angular, frame: base, direction: [0, 0, 1]}\n"
                             "control: {mode: autonomous, c_U_angular: 1.0}\n"
                             "hand:\n  script:\n    - rotate: {axis: [0, 0, 1], angle_deg: 360, angular_speed_dps: 45}\n");
  const auto& t = o.ticks;
  long limited = 0, checked = 0;
  for (std::size_t i = 0; i < t.at("t").size(); ++i) {
    const Vec3 e(t.at("ev_px")[i], t.at("ev_py")[i], t.at("ev_pz")[i]);
    const Vec3 v(t.at("xc_vx")[i], t.at("xc_vy")[i], t.at("xc_vz")[i]);
    limited += t.at("saturated")[i] > 0;
    if (5 * e.norm() >= 0.1) continue;  // the compensation alone at its limit
    ++checked;
    ASSERT_LT((v - 5 * e).norm(), 1e-9) << "tick " << i;
  }
  EXPECT_GT(limited, 100) << "the hand was limited";
  EXPECT_GT(checked, 1000);
}

const char* kFreeTranslation =
    "fixture:\n  units:\n"
    "    - {kind: linear, frame: base, direction: [1, 0, 0], name: x}\n"
    "    - {kind: linear, frame: base, direction: [0, 1, 0], name: y}\n"
    "    - {kind: linear, frame: base, direction: [0, 0, 1], name: z}\n"
    "control: {mode: none}\n";

TEST(Faults, AJointReachingItsLimitStopsShortOfItAndTheRunGoesOn) {
  // S1 at 170 deg (limit 177), the hand pulling the tool around the base.
  const Outcome o = RunFault("limit", std::string("duration_s: 5\nstart: {joints_deg: [170, 15, 100, 0, -25, -90]}\n") +
                                     kFreeTranslation +
                                     "hand:\n  script:\n"
                                     "    - stroke: {direction: [-0.1736, -0.9848, 0], amplitude_mm: 300, speed_mps: 0.1}\n");
  EXPECT_EQ(o.summary["status"], "completed");
  EXPECT_GT(o.summary["safety"]["joint_limit"]["ticks"].get<long>(), 50);
  EXPECT_EQ(o.summary["safety"]["joint_limit_first_joint"], "S1");
  EXPECT_LT(Max(o.ticks.at("q_s1")), 177 * kPi / 180);  // never at the limit
  EXPECT_GT(Max(o.ticks.at("q_s1")), 175 * kPi / 180);  // but it got there
}

TEST(Faults, NearTheWristSingularityTheArmDoesNotLurch) {
  // W1 at 1 deg: E2 and W2 almost aligned; the hand moves the tool along y.
  const Outcome o = RunFault("singular", std::string("duration_s: 3\nstart: {joints_deg: [0, 15, 100, 0, 1, 0]}\n") +
                                        kFreeTranslation +
                                        "hand:\n  script:\n"
                                        "    - stroke: {direction: [0, 1, 0], amplitude_mm: 100, speed_mps: 0.05}\n");
  EXPECT_EQ(o.summary["status"], "completed");
  EXPECT_GT(o.summary["safety"]["near_singular"]["ticks"].get<long>(), 0);
  EXPECT_LT(o.summary["safety"]["min_jacobian_sigma"].get<double>(), 0.04);
  // Undamped, a sigma this small turns a 1 cm/s error into metres a second at
  // the wrist. Damped: the tool turns slower than the twist limit.
  EXPECT_LT(o.summary["safety"]["max_tcp_angular_speed_radps"].get<double>(), o.scenario.control.limits.angular_radps);
  EXPECT_LT(o.summary["safety"]["max_tcp_speed_mps"].get<double>(), o.scenario.control.limits.linear_mps);
}

}  // namespace
}  // namespace vfsim
