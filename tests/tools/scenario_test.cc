// Scenario loading: defaults, variants, --set, and the refusal of bad input
// with file:line: key: what (allowed: ...).
#include "tools/scenario/fit_file.h"
#include "tools/scenario/schema.h"
#include "tools/scenario/paper_values.h"
#include "tools/scenario/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <iterator>

#include "tests/source_tree.h"
#include "tests/tools/test_files.h"
#include "tools/experiment/experiment.h"

namespace vfsim {
namespace {



TEST(Scenario, DefaultsAreThePapersSetup) {
  const Scenario s = LoadScenario(WriteTestFile("empty.yaml", "{}\n"), "", {});
  EXPECT_EQ(s.name, "empty");
  EXPECT_EQ(s.duration_s, 20);
  EXPECT_LT((s.target.p - Vec3(0.621, 0, 0.548)).norm(), 1e-12);
  // rpy [-90, 0, -90] as Rz Ry Rx: TCP z along base x (worked by hand).
  EXPECT_LT((s.target.R * Vec3::UnitZ() - Vec3::UnitX()).norm(), 1e-12);
  // The start defaults to the target, solved by IK near the paper's joints.
  EXPECT_NEAR(s.q0[2] * 180 / kPi, 100.1, 0.1);
  EXPECT_EQ(s.control.mode, CompensationMode::kNone);
  ASSERT_TRUE(s.hand.has_value());
  EXPECT_TRUE(s.hand->script.empty());
}

// One fact, one place: an empty scenario gives each library struct exactly
// its own default-constructed value (the schema reads its defaults from them).
TEST(Scenario, AnEmptyScenarioGivesEveryStructItsOwnDefaults) {
  const Scenario s = LoadScenario(WriteTestFile("empty.yaml", "{}\n"), "", {});
  const ControllerConfig c;
  EXPECT_EQ(s.control.gains.c_U, c.gains.c_U);
  EXPECT_EQ(s.control.gains.c_V, c.gains.c_V);
  EXPECT_EQ(s.control.k_d, c.k_d);
  EXPECT_EQ(s.control.k_V_per_s, c.k_V_per_s);
  EXPECT_EQ(s.control.deadband.force_N, c.deadband.force_N);
  EXPECT_EQ(s.control.deadband.torque_Nm, c.deadband.torque_Nm);
  EXPECT_EQ(s.control.thresholds.pos_manual_m, c.thresholds.pos_manual_m);
  EXPECT_EQ(s.control.thresholds.pos_autonomous_m, c.thresholds.pos_autonomous_m);
  EXPECT_EQ(s.control.thresholds.ori_manual_rad, c.thresholds.ori_manual_rad);
  EXPECT_EQ(s.control.thresholds.ori_autonomous_rad, c.thresholds.ori_autonomous_rad);
  EXPECT_EQ(s.control.limits.linear_mps, c.limits.linear_mps);
  EXPECT_EQ(s.control.limits.angular_radps, c.limits.angular_radps);
  const LoopConfig l;
  EXPECT_EQ(s.loop.control_rate_hz, l.control_rate_hz);
  EXPECT_EQ(s.loop.settle_s, l.settle_s);
  EXPECT_EQ(s.loop.fault_stop_s, l.fault_stop_s);
  EXPECT_EQ(s.loop.command_delay_steps, l.command_delay_steps);
  EXPECT_EQ(s.loop.bound_pos_m, l.bound_pos_m);
  EXPECT_EQ(s.loop.bound_ori_rad, l.bound_ori_rad);
  EXPECT_EQ(s.loop.servo.bandwidth_hz, l.servo.bandwidth_hz);
  EXPECT_EQ(s.loop.servo.integral_corner_hz, l.servo.integral_corner_hz);
  EXPECT_EQ(s.loop.servo.velocity_scale_error, l.servo.velocity_scale_error);
  EXPECT_EQ(s.loop.sensor.force_noise_N, l.sensor.force_noise_N);
  EXPECT_EQ(s.loop.sensor.torque_noise_Nm, l.sensor.torque_noise_Nm);
  EXPECT_EQ(s.loop.sensor.force_range_N, l.sensor.force_range_N);
  EXPECT_EQ(s.loop.sensor.tare_s, l.sensor.tare_s);
  EXPECT_EQ(s.loop.sensor.lowpass_hz, l.sensor.lowpass_hz);
  ASSERT_TRUE(s.hand.has_value());
  const HandSpec h;
  EXPECT_EQ(s.hand->impedance.stiffness_N_per_m, h.impedance.stiffness_N_per_m);
  EXPECT_EQ(s.hand->imperfections.tremor_hz_max, h.imperfections.tremor_hz_max);
  EXPECT_EQ(s.hand->effort.max_lead_m, h.effort.max_lead_m);
  EXPECT_EQ(s.hand->effort.max_lead_rad, h.effort.max_lead_rad);
  EXPECT_EQ(s.hand->effort.bias_direction_B, h.effort.bias_direction_B);
  // A script segment's defaults are HandSegment's.
  const Scenario seg = LoadScenario(WriteTestFile("seg.yaml", "hand: {script: [{stroke: {}}, {rotate: {}}]}\n"), "", {});
  const HandSegment d;
  EXPECT_EQ(seg.hand->script[0].amplitude_m, d.amplitude_m);
  EXPECT_EQ(seg.hand->script[0].speed_mps, d.speed_mps);
  EXPECT_EQ(seg.hand->script[1].angle_rad, d.angle_rad);
  EXPECT_EQ(seg.hand->script[1].angular_speed_radps, d.angular_speed_radps);
}

// A library's refusal names the key that is wrong, at its line.
TEST(Scenario, InvertedOrientationThresholdsNameTheOrientationKey) {
  const std::string f = WriteTestFile("thr.yaml", "control:\n  mode: combined\n  thresholds:\n    ori_autonomous_deg: 3\n");
  const std::string msg = ScenarioRefusal(f);
  EXPECT_NE(msg.find(f + ":4: control.thresholds.ori_autonomous_deg: not below ori_manual_deg"), std::string::npos)
      << msg;
  EXPECT_EQ(msg.find("pos_autonomous"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("_rad"), std::string::npos) << "no internal names: " << msg;
  EXPECT_EQ(msg.find("(allowed: "), msg.rfind("(allowed: ")) << "one allowed, not nested: " << msg;
}

TEST(Scenario, VariantsOverrideTheBaseAndSetOverridesBoth) {
  const std::string f = WriteTestFile("variants.yaml",
                              "base:\n"
                              "  duration_s: 7\n"
                              "  control: {mode: manual, k_d: 0.5, c_V: 0.2}\n"
                              "scenarios:\n"
                              "  a: {control: {k_d: 0.7}}\n"
                              "  b: {duration_s: 3}\n");
  EXPECT_EQ(ScenarioNames(f), (std::vector<std::string>{"a", "b"}));
  const Scenario a = LoadScenario(f, "a", {});
  EXPECT_EQ(a.duration_s, 7);
  EXPECT_EQ(a.control.k_d, 0.7);
  EXPECT_EQ(a.control.mode, CompensationMode::kManual) << "the base's other control keys stay";
  EXPECT_EQ(a.control.gains.c_V[0], 0.2);
  const Scenario b = LoadScenario(f, "b", {"control.k_d=0.1", "seed=42", "target.p_mm=[600, 10, 500]"});
  EXPECT_EQ(b.duration_s, 3);
  EXPECT_EQ(b.control.k_d, 0.1);
  EXPECT_EQ(b.seed, 42u);
  EXPECT_LT((b.target.p - Vec3(0.6, 0.01, 0.5)).norm(), 1e-12);
  EXPECT_NE(ScenarioRefusal(f).find("choose one with --name (allowed: a, b)"), std::string::npos);
  EXPECT_NE(ScenarioRefusal(f, "c").find("no scenario named 'c' (allowed: a, b)"), std::string::npos);
}

TEST(Scenario, RefusesWithFileLineKeyAndAllowedValues) {
  const std::string f = WriteTestFile("bad_mode.yaml", "duration_s: 5\ncontrol:\n  mode: magic\n");
  EXPECT_EQ(ScenarioRefusal(f), f + ":3: control.mode: 'magic' is not one of the choices "
                            "(allowed: none, manual, autonomous, combined)");
  const std::string g = WriteTestFile("bad_key.yaml", "duration_s: 5\ncontrol:\n  k_dd: 0.9\n");
  const std::string msg = ScenarioRefusal(g);
  EXPECT_EQ(msg.rfind(g + ":3: control.k_dd: unknown key (allowed: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("k_d"), std::string::npos);
  const std::string h = WriteTestFile("bad_type.yaml", "duration_s: soon\n");
  EXPECT_EQ(ScenarioRefusal(h), h + ":1: duration_s: not a number (allowed: 0.01 .. 36000 s)");
  const std::string i = WriteTestFile("bad_range.yaml", "\n\ncontrol: {k_d: 1.5}\n");
  EXPECT_EQ(ScenarioRefusal(i), i + ":3: control.k_d: 1.5 is out of range (allowed: 0 .. 1)");
  const std::string j = WriteTestFile("bad_syntax.yaml", "a: [1, 2\nb: 3\n");
  EXPECT_NE(ScenarioRefusal(j).find(j + ":"), std::string::npos);
  EXPECT_NE(ScenarioRefusal(j).find("YAML syntax error"), std::string::npos);
  const std::string k = WriteTestFile("bad_list.yaml", "target: {p_mm: [1, 2]}\n");
  EXPECT_NE(ScenarioRefusal(k).find(k + ":1: target.p_mm: expected a list of 3 numbers"), std::string::npos);
}

TEST(Scenario, RefusesBadSetOverridesNamingThem) {
  const std::string f = WriteTestFile("plain.yaml", "duration_s: 5\n");
  EXPECT_EQ(ScenarioRefusal(f, "", {"control.k_d=2"}),
            "--set control.k_d=2: control.k_d: 2 is out of range (allowed: 0 .. 1)");
  EXPECT_NE(ScenarioRefusal(f, "", {"nonsense"}).find("--set nonsense: expected key=value"), std::string::npos);
  EXPECT_NE(ScenarioRefusal(f, "", {"contrl.mode=none"}).find("contrl: unknown key"), std::string::npos);
  // One key set twice to two values: neither is taken (before issue 33's
  // last look the first stood, and the second was dropped without a word),
  // also when one of them sets it inside a map. The same value twice is one.
  EXPECT_EQ(ScenarioRefusal(f, "", {"control.k_d=0.3", "seed=2", "control.k_d=0.7"}),
            "--set control.k_d=0.7: control.k_d is also set by --set control.k_d=0.3 (allowed: each key once, or "
            "twice to the same value)");
  EXPECT_NE(ScenarioRefusal(f, "", {"control={k_d: 0.3}", "control.k_d=0.7"}).find("control.k_d is also set by"),
            std::string::npos);
  EXPECT_EQ(LoadScenario(f, "", {"control.k_d=0.3", "control.k_d=0.3"}).control.k_d, 0.3);
}

TEST(Scenario, RefusesWhatOnlyTheModelCanTell) {
  const std::string far = WriteTestFile("far.yaml", "target: {p_mm: [2500, 0, 500]}\n");
  EXPECT_NE(ScenarioRefusal(far).find("out of reach"), std::string::npos) << ScenarioRefusal(far);
  const std::string model = WriteTestFile("model.yaml", "robot: {model: /nowhere/pa10.xml}\n");
  EXPECT_NE(ScenarioRefusal(model).find(model + ":1: robot.model: /nowhere/pa10.xml: cannot read"), std::string::npos)
      << ScenarioRefusal(model);
  const std::string tool = WriteTestFile("tool.yaml", "robot: {tool: spoon}\n");
  EXPECT_NE(ScenarioRefusal(tool).find("robot.tool: no tool file"), std::string::npos);
  EXPECT_NE(ScenarioRefusal(tool).find("pointer"), std::string::npos) << "lists the tools there are";
  const std::string fixture = WriteTestFile("fixture.yaml",
                                    "fixture:\n  units:\n"
                                    "    - {kind: linear, direction: [0, 1, 0]}\n"
                                    "    - {kind: linear, direction: [0, -2, 0], name: again}\n");
  const std::string msg = ScenarioRefusal(fixture);
  EXPECT_EQ(msg.rfind(fixture + ":4: fixture.units[1].direction: linear unit 1 'again'", 0), 0u) << msg;
  EXPECT_EQ(msg.find("(allowed:"), msg.rfind("(allowed:")) << "one allowed clause: " << msg;
  EXPECT_NE(msg.find("linearly dependent"), std::string::npos);
  // The path library names its own field (waypoints[2]); the loader names the file's key and line.
  const std::string path = WriteTestFile("path.yaml",
                                         "fixture:\n  path:\n    waypoints:\n"
                                         "      - {p_mm: [621, -50, 548]}\n"
                                         "      - {p_mm: [621, 50, 548]}\n"
                                         "      - {p_mm: [621, 50, 548]}\n");
  const std::string repeated = ScenarioRefusal(path);
  EXPECT_EQ(repeated.rfind(path + ":6: fixture.path.waypoints[2].p_mm: the same point as the waypoint before it", 0), 0u)
      << repeated;
  const std::string one = WriteTestFile("one.yaml", "fixture:\n  path:\n    waypoints:\n      - {p_mm: [621, -50, 548]}\n");
  EXPECT_NE(ScenarioRefusal(one).find(":4: fixture.path.waypoints: 1 waypoints (allowed: at least 2)"), std::string::npos)
      << ScenarioRefusal(one);
  const std::string band = WriteTestFile("band.yaml", "control: {thresholds: {pos_manual_mm: 1, pos_autonomous_mm: 2}}\n");
  EXPECT_NE(ScenarioRefusal(band).find("control.thresholds.pos_autonomous_mm"), std::string::npos) << ScenarioRefusal(band);
}

TEST(Scenario, HandScriptsAreReadAndCheckedPerSegment) {
  const std::string f = WriteTestFile("hand.yaml",
                              "hand:\n  script:\n"
                              "    - stroke: {amplitude_mm: 100, speed_mps: 0.04, count: 2}\n"
                              "    - rotate: {angle_deg: 90}\n"
                              "    - push: {duration_s: 2, force_N: [1, 2, 3]}\n");
  const Scenario s = LoadScenario(f, "", {});
  ASSERT_EQ(s.hand->script.size(), 3u);
  EXPECT_EQ(s.hand->script[0].motion, HandMotion::kStroke);
  EXPECT_EQ(s.hand->script[0].amplitude_m, 0.1);
  EXPECT_EQ(s.hand->script[0].count, 2);
  EXPECT_NEAR(s.hand->script[1].angle_rad, kPi / 2, 1e-15);
  EXPECT_LT((s.hand->script[1].pivot_B - s.target.p).norm(), 1e-9) << "pivots about the start TCP";
  EXPECT_EQ(s.hand->script[2].wrench_B.head<3>(), Vec3(1, 2, 3));
  const std::string g = WriteTestFile("bad_hand.yaml", "hand:\n  script:\n    - wiggle: {}\n");
  EXPECT_EQ(ScenarioRefusal(g), g + ":3: hand.script[0]: 'wiggle' is not a known kind (allowed: stroke, rotate, hold, release, push)");
}

// The resolved scenario, loaded again, is the same scenario.
TEST(Scenario, ResolvedScenarioRoundTrips) {
  const Scenario a = LoadScenario(WriteTestFile("rt.yaml", "control: {mode: combined, k_V: 3.3}\nsensor: {lowpass_hz: 12.5}\n"),
                                  "", {"seed=9"});
  YAML::Emitter e;
  e << a.resolved;
  const Scenario b = LoadScenario(WriteTestFile("rt_resolved.yaml", e.c_str()), "", {});
  YAML::Emitter e2;
  e2 << b.resolved;
  EXPECT_EQ(std::string(e.c_str()), std::string(e2.c_str()));
  EXPECT_EQ(b.seed, 9u);
  EXPECT_EQ(b.control.k_V_per_s, 3.3);
  EXPECT_EQ(b.loop.sensor.torque_resolution_Nm, 1.0 / 376) << "exact, not rounded";
  EXPECT_EQ(b.q0, a.q0);
}

// Every field the loader reads is documented in scenarios/README.md.
void CollectKeys(const YAML::Node& node, const std::string& prefix, std::vector<std::string>* keys) {
  if (!node.IsMap()) return;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = prefix.empty() ? it->first.as<std::string>() : prefix + "." + it->first.as<std::string>();
    if (it->second.IsMap() && it->second.size() > 0) {
      if (key == "target" || key == "start.tcp" || key == "robot.ee_tcp") {  // poses: documented as one
        keys->push_back(key);
        continue;
      }
      CollectKeys(it->second, key, keys);
    } else {
      keys->push_back(key);  // leaves and lists (their items are documented as key[i].field)
    }
  }
}

TEST(Scenario, EveryFieldIsDocumented) {
  const Scenario s = LoadScenario(
      WriteTestFile("all.yaml",
            "robot: {ee_tcp: {p_mm: [0, 0, 10]}}\n"
            "start: {tcp: {p_mm: [621, 0, 554], rpy_deg: [-90, 0, -90]}}\n"
            "control: {C_U: [1, 1, 1, 1, 1, 1], C_V: [0, 0, 0, 0, 0, 0]}\n"
            "fixture: {units: [{kind: linear, direction: [0, 1, 0]}]}\n"
            "hand: {script: [{stroke: {}}, {rotate: {}}, {hold: {}}, {push: {}}]}\n"),
      "", {});
  std::vector<std::string> keys;
  CollectKeys(s.resolved, "", &keys);
  keys.push_back("start.joints_deg");  // the alternative to start.tcp
  ASSERT_GT(keys.size(), 50u) << "the walk found the whole tree";
  std::ifstream in(vfsim::testing::SourceTree() + "/scenarios/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string& key : keys) EXPECT_NE(readme.find("`" + key + "`"), std::string::npos) << key;
  for (const char* item : {"fixture.units[i].kind", "fixture.units[i].direction", "hand.script[i].stroke",
                           "hand.script[i].rotate", "hand.script[i].hold", "hand.script[i].push"})
    EXPECT_NE(readme.find(std::string("`") + item + "`"), std::string::npos) << item;
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

const char* kFit =
    "kind: fit\ncommand: test\nobjective: 0\nevaluations: 0\n"
    "shared:\n  servo: {bandwidth_hz: 77}\n"
    "experiments:\n  stroke:\n    hand: {effort: {bias_N: 0.2}}\n  other: {}\n";

// A scenario reads a fit's shared values and its experiment's, below --set
// and above nothing else; with any number of --set layers (an insert into
// the layer list once overwrote the file's own layers with the fit's).
TEST(Calibration, AScenarioReadsItsFitUnderAnyNumberOfSets) {
  WriteTestFile("fit.yaml", kFit);
  const std::string f = WriteTestFile("with_fit.yaml",
                              "base:\n  calibration: {file: fit.yaml, experiment: stroke}\n  duration_s: 3\n"
                              "  control: {k_d: 0.5}\nscenarios:\n  a: {control: {c_V: 0.25}}\n");
  // Six keys none of the checks below reads (a key is set once: see
  // Scenario.RefusesBadSetOverridesNamingThem).
  const std::vector<std::string> keys = {"seed=3",
                                         "control.limits.linear_mps=0.1",
                                         "control.limits.angular_radps=0.5",
                                         "control.deadband.force_N=1",
                                         "control.deadband.torque_Nm=0.05",
                                         "hand.pace=1"};
  for (int n = 0; n <= 6; ++n) {
    const std::vector<std::string> sets(keys.begin(), keys.begin() + n);
    const Scenario s = LoadScenario(f, "a", sets);
    EXPECT_EQ(s.loop.servo.bandwidth_hz, 77) << n << " sets";
    EXPECT_EQ(s.hand->effort.bias_N, 0.2) << n << " sets";
    EXPECT_EQ(s.duration_s, 3) << n << " sets: the base is still there";
    EXPECT_EQ(s.control.k_d, 0.5) << n << " sets";
    EXPECT_EQ(s.control.gains.c_V[0], 0.25) << n << " sets: and the variant";
    EXPECT_FALSE(s.resolved["calibration"]) << "the resolved scenario holds the values, not the reference";
    EXPECT_EQ(s.resolved["servo"]["bandwidth_hz"].as<double>(), 77);
  }
  // --set wins over the fit, as vfsim calibrate needs.
  EXPECT_EQ(LoadScenario(f, "a", {"servo.bandwidth_hz=90"}).loop.servo.bandwidth_hz, 90);
}

TEST(Calibration, ABadReferenceOrAValueSetTwiceIsRefusedNamingFileLineAndKey) {
  WriteTestFile("fit.yaml", kFit);
  EXPECT_NE(ScenarioRefusal(WriteTestFile("twice.yaml", "calibration: {file: fit.yaml, experiment: stroke}\nservo:\n  bandwidth_hz: 50\n"))
                .find("twice.yaml:3: servo.bandwidth_hz: also set by the calibration at "),
            std::string::npos);
  EXPECT_NE(ScenarioRefusal(WriteTestFile("noexp.yaml", "calibration: {file: fit.yaml, experiment: twist}\n"))
                .find("noexp.yaml:1: calibration.experiment: 'twist' is not in"),
            std::string::npos);
  EXPECT_NE(ScenarioRefusal(WriteTestFile("noexp.yaml", "calibration: {file: fit.yaml, experiment: twist}\n")).find("(allowed: stroke, other)"),
            std::string::npos);
  EXPECT_NE(ScenarioRefusal(WriteTestFile("nofile.yaml", "calibration: {file: missing.yaml, experiment: a}\n")).find("missing.yaml: no such file"),
            std::string::npos);
  WriteTestFile("badfit.yaml", "kind: fit\ncommand: x\nobjective: 0\nevaluations: 0\nshared:\n"
                               "  servo: {bandwith_hz: 77}\nexperiments: {a: {}}\n");
  EXPECT_NE(ScenarioRefusal(WriteTestFile("usesbad.yaml", "calibration: {file: badfit.yaml, experiment: a}\n"))
                .find("badfit.yaml:6: servo.bandwith_hz: unknown key"),
            std::string::npos);
}

// fit.yaml's one reader gives back what its one writer wrote: each committed
// fit, read and written again, is the same text (from `kind:` on: the opening
// comment is not read back).
TEST(FitFile, EachCommittedFitReadsBackAndWritesTheSameText) {
  for (const char* name : {"fitted.yaml", "crosscheck_table1.fit.yaml", "crosscheck_table2.fit.yaml",
                           "sensitivity.fit.yaml"}) {
    const std::string path = vfsim::testing::SourceTree() + "/scenarios/paper/" + name;
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const FitFile fit = ReadFit(path);
    const std::string again = FitYaml(fit);
    const std::string a = text.str(), b = again;
    ASSERT_NE(a.find("\nkind: fit"), std::string::npos) << name;
    EXPECT_EQ(a.substr(a.find("\nkind: fit")), b.substr(b.find("\nkind: fit"))) << name;
    EXPECT_FALSE(fit.residuals.empty()) << name;
  }
  const FitFile s = ReadFit(vfsim::testing::SourceTree() + "/scenarios/paper/sensitivity.fit.yaml");
  EXPECT_FALSE(s.sensitivity.empty());
  const FitFile f = ReadFit(vfsim::testing::SourceTree() + "/scenarios/paper/fitted.yaml");
  EXPECT_FALSE(f.chosen.empty());
  EXPECT_FALSE(f.parameters.empty());
}

// FitYaml writes only the keys ReadFit's declaration has, and every one of
// them: its written keys walked against the declaration (lists through their
// element, the value trees and lists of scalars as the leaves they are).
void ExpectDeclared(const YAML::Node& n, const FieldDoc& doc, const std::string& path, std::set<std::string>* seen) {
  if (doc.kind == FieldDoc::Kind::kExternal || !n.IsMap()) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const FieldDoc* f = nullptr;
    for (const FieldDoc& c : doc.children)
      if (c.key == key) f = &c;
    ASSERT_NE(f, nullptr) << "FitYaml writes " << path + key << ", which the fit's declaration does not have";
    seen->insert(path + key);
    if (f->kind == FieldDoc::Kind::kList) {
      const YAML::Node list = it->second;  // held: iterating the temporary dangles (GCC 12 says so)
      for (std::size_t i = 0; i < list.size(); ++i) ExpectDeclared(list[i], f->children[0], path + key + "[i].", seen);
    } else {
      ExpectDeclared(it->second, *f, path + key + ".", seen);
    }
  }
}

TEST(FitFile, ItsWriterWritesEveryDeclaredKeyAndNoOther) {
  const FieldDoc doc = FitSchema();
  std::set<std::string> seen;
  for (const char* name : {"fitted.yaml", "sensitivity.fit.yaml"}) {
    const FitFile fit = ReadFit(vfsim::testing::SourceTree() + "/scenarios/paper/" + name);
    ExpectDeclared(YAML::Load(FitYaml(fit)), doc, "", &seen);
  }
  // No committed fit has a value at its bound: one made so writes the probe's key too.
  FitFile at_bound = ReadFit(vfsim::testing::SourceTree() + "/scenarios/paper/fitted.yaml");
  ASSERT_FALSE(at_bound.parameters.empty());
  at_bound.parameters[0].at_bound = "min";
  at_bound.parameters[0].moves_targets_by = 0.5;
  ExpectDeclared(YAML::Load(FitYaml(at_bound)), doc, "", &seen);
  std::vector<std::string> declared;
  const std::function<void(const FieldDoc&, const std::string&)> walk = [&](const FieldDoc& d, const std::string& path) {
    for (const FieldDoc& c : d.children) {
      declared.push_back(path + c.key);
      if (c.kind == FieldDoc::Kind::kList) walk(c.children[0], path + c.key + "[i].");
      else if (c.kind == FieldDoc::Kind::kMap) walk(c, path + c.key + ".");
    }
  };
  walk(doc, "");
  for (const std::string& key : declared) EXPECT_TRUE(seen.count(key)) << key << " is declared but no committed fit writes it";
}

// A file that is not a fit vfsim wrote is refused with its line and key.
TEST(FitFile, AFitWithAKeyUnknownOrMissingIsRefusedNamingFileLineAndKey) {
  const std::string head = "kind: fit\ncommand: x\nobjective: 0\nevaluations: 3\nshared: {}\nexperiments: {a: {}}\n";
  EXPECT_EQ(ReadFit(WriteTestFile("ok.fit.yaml", head)).evaluations, 3);
  const auto refusal = [](const std::string& file) {
    try {
      ReadFit(file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(read)");
  };
  EXPECT_NE(refusal(WriteTestFile("extra.fit.yaml", head + "residual: []\n")).find("extra.fit.yaml:7: residual: unknown key"),
            std::string::npos);
  EXPECT_NE(refusal(WriteTestFile("nocommand.fit.yaml", "kind: fit\nobjective: 0\nevaluations: 0\nshared: {}\nexperiments: {}\n"))
                .find("command: missing"),
            std::string::npos);
  EXPECT_NE(refusal(WriteTestFile("badbound.fit.yaml",
                                  head + "parameters:\n  - {key: k, experiment: '', value: 1, min: 0, max: 2, at_bound: top}\n"))
                .find("badbound.fit.yaml:8: parameters[0].at_bound"),
            std::string::npos);
  EXPECT_NE(refusal(WriteTestFile("notfit.fit.yaml", "kind: calibration\n")).find("vfsim calibrate"), std::string::npos);
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// An arm of one's own: models/pa10.xml with every element vfsim looks up
// renamed, declared in robot.names, runs exactly as the PA10 does; a name the
// model lacks is bad input naming the element and the key.
std::string RenamedArm() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TestDir()) / "renamed_arm";
  fs::create_directories(dir);
  fs::copy(vfsim::testing::SourceTree() + "/models/tool.xml", dir / "tool.xml", fs::copy_options::overwrite_existing);
  std::ifstream in(vfsim::testing::SourceTree() + "/models/pa10.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace_all = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size()))
      xml.replace(at, from.size(), to);
  };
  const char* joints[] = {"S1", "S2", "E1", "E2", "W1", "W2"};
  for (int j = 0; j < 6; ++j) {
    const std::string n = std::to_string(j + 1);
    replace_all("<joint name=\"" + std::string(joints[j]) + "\"", "<joint name=\"j" + n + "\"");
    replace_all("<motor name=\"" + std::string(joints[j]) + "\" joint=\"" + joints[j] + "\"",
                "<motor name=\"m" + n + "\" joint=\"j" + n + "\"");
  }
  replace_all("<site name=\"ft\"", "<site name=\"wrist\"");
  replace_all("site=\"ft\"", "site=\"wrist\"");
  replace_all("<force name=\"ft_force\"", "<force name=\"wrench_f\"");
  replace_all("name=\"joint_speed_limit\"", "name=\"qdot_max\"");
  std::ofstream(dir / "arm.xml") << xml;
  return (dir / "arm.xml").string();
}

TEST(Robots, AnArmOfOnesOwnWithItsNamesDeclaredRunsAsThePa10) {
  const std::string arm = RenamedArm();
  const std::string run =
      "duration_s: 1\nfixture:\n  units: [{kind: linear, frame: base, direction: [0, 1, 0]}]\n"
      "hand:\n  script: [{stroke: {amplitude_mm: 20, speed_mps: 0.04}}]\n";
  const std::string names =
      "robot:\n  model: " + arm +
      "\n  names: {joints: j1 j2 j3 j4 j5 j6, actuators: m1 m2 m3 m4 m5 m6, ft_site: wrist, force_sensor: wrench_f, "
      "speed_limits: qdot_max}\n";
  const Scenario pa10 = LoadScenario(WriteTestFile("pa10.yaml", run), "", {});
  const Scenario own = LoadScenario(WriteTestFile("own.yaml", run + names), "", {});
  EXPECT_EQ(own.robot_names.joints[5], "j6");
  EXPECT_EQ(own.resolved["robot"]["names"]["ft_site"].as<std::string>(), "wrist");
  EXPECT_FALSE(pa10.resolved["robot"]["names"].IsDefined());  // the PA10's scenarios are unchanged
  const RunOutcome a = RunInMemory(pa10, *LoadRobot(pa10)), b = RunInMemory(own, *LoadRobot(own));
  ASSERT_EQ(a.result.status, RunStatus::kCompleted);
  EXPECT_EQ(b.result.status, RunStatus::kCompleted);
  EXPECT_EQ(a.result.ticks, b.result.ticks);
  EXPECT_EQ(a.metrics.sum_pos_mm, b.metrics.sum_pos_mm);  // bit for bit: the same arm
  EXPECT_EQ(a.metrics.max_hand_force_N, b.metrics.max_hand_force_N);
  EXPECT_GT(a.metrics.max_travel_mm, 5);  // and it moved (a 20 mm stroke, 1 s of it)

  // Names the model lacks, or the wrong count.
  const auto refusal = [&](const std::string& bad) {
    return ScenarioRefusal(WriteTestFile("bad_names.yaml", run + "robot:\n  model: " + arm + "\n  names: " + bad + "\n"));
  };
  EXPECT_NE(refusal("{ft_site: wrist, force_sensor: nope, joints: j1 j2 j3 j4 j5 j6, actuators: m1 m2 m3 m4 m5 m6, "
                    "speed_limits: qdot_max}")
                .find("the model has no sensor named 'nope' (robot.names.force_sensor)"),
            std::string::npos);
  // The count is the names' (any up to kMaxJoints), and it must be all the model moves.
  EXPECT_NE(refusal("{joints: j1 j2 j3}").find("robot.names.actuators: 6 names for 3 joints (allowed: one actuator per joint"),
            std::string::npos)
      << refusal("{joints: j1 j2 j3}");
  EXPECT_NE(refusal("{joints: j1 j2 j3 j4 j5 j6 j1 j2 j3, actuators: m1 m2 m3 m4 m5 m6 m1 m2 m3}")
                .find("robot.names.joints: 9 names (allowed: 1 to 8 names, space-separated"),
            std::string::npos);
  EXPECT_NE(refusal("{joints: j1 j2 j3, actuators: m1 m2 m3, ft_site: wrist, force_sensor: wrench_f}")
                .find("robot.names lists 3 joints, the model has 6 degrees of freedom"),
            std::string::npos);
  EXPECT_NE(refusal("{joints: j1 j2 j3 j4 j5 j1, actuators: m1 m2 m3 m4 m5 m1, ft_site: wrist, force_sensor: wrench_f}")
                .find("names joint j1 twice"),
            std::string::npos);
  // Without names, the renamed arm is refused naming the first element missing.
  EXPECT_NE(ScenarioRefusal(WriteTestFile("no_names.yaml", run + "robot: {model: " + arm + "}\n"))
                .find("the model has no joint named 'S1' (robot.names.joints[0])"),
            std::string::npos);
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// The paper's values, read once and strictly by everything that needs them.
TEST(PaperValuesFile, TheCommittedValuesReadAsThePaperPrintsThem) {
  const PaperValues p = ReadPaperValues(vfsim::testing::SourceTree() + "/scenarios/paper/paper_values.yaml");
  EXPECT_EQ(p.table1.at("none").pos_mm, 6.4582);   // Table I
  EXPECT_EQ(p.table2.at("autonomous").pos_mm, 0.435);  // Table II
  EXPECT_EQ(p.Value("table2.manual.ori_deg"), 0.0440);
  EXPECT_FALSE(p.Value("table3.none.pos_mm"));
  EXPECT_FALSE(p.Value("table1.none.speed"));
  EXPECT_EQ(p.kd_values, (std::vector<std::string>{"0", "0.1", "0.3", "0.5", "0.7", "0.9", "0.99"}));
  EXPECT_EQ(p.k_d, 0.9);
  EXPECT_TRUE(p.Deviates("translational.manual_ori_about_none"));
  EXPECT_FALSE(p.Deviates("pivot.none_ori_increases"));  // reproduced since the wrist's reading
  EXPECT_FALSE(p.Deviates("translational.autonomous_best"));
}

TEST(PaperValuesFile, AnythingMissingUnknownOrNotANumberIsRefusedNamingFileLineAndKey) {
  const std::string good =
      "kind: paper_values\n"
      "table1:\n  none: {pos_mm: 1, ori_deg: 1}\n  manual: {pos_mm: 1, ori_deg: 1}\n  autonomous: {pos_mm: 1, ori_deg: 1}\n"
      "table2:\n  none: {pos_mm: 1, ori_deg: 1}\n  manual: {pos_mm: 1, ori_deg: 1}\n  autonomous: {pos_mm: 1, ori_deg: 1}\n"
      "kd_values: [0, 0.5]\ngains: {k_d: 0.9, k_V: 5}\n";
  EXPECT_NO_THROW(ReadPaperValues(WriteTestFile("pv_good.yaml", good)));
  const auto refusal = [](const std::string& name, const std::string& text) {
    const std::string f = WriteTestFile(name, text);
    try {
      ReadPaperValues(f);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string f = TestDir() + "/pv_extra.yaml";
  EXPECT_NE(refusal("pv_extra.yaml", good + "table3: {}\n").find(f + ":12: table3: unknown key"), std::string::npos)
      << refusal("pv_extra.yaml", good + "table3: {}\n");
  std::string no_auto = good;
  no_auto.replace(no_auto.rfind("  autonomous"), std::string("  autonomous: {pos_mm: 1, ori_deg: 1}\n").size(), "");
  EXPECT_NE(refusal("pv_missing.yaml", no_auto).find("table2.autonomous: missing"), std::string::npos)
      << refusal("pv_missing.yaml", no_auto);
  std::string bad_kd = good;
  bad_kd.replace(bad_kd.find("[0, 0.5]"), 8, "[0, half]");
  EXPECT_NE(refusal("pv_kd.yaml", bad_kd).find(":10: kd_values: 'half' is not a number"), std::string::npos)
      << refusal("pv_kd.yaml", bad_kd);
  EXPECT_NE(refusal("pv_kind.yaml", good.substr(good.find('\n') + 1)).find("kind"), std::string::npos);
}

}  // namespace
}  // namespace vfsim
