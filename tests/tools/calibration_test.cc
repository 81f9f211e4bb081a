// vfsim calibrate: it recovers a knob's known value from a run made with it,
// and it refuses bad calibration files as the loader refuses scenarios.
#include "tools/experiment/calibration.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tools/experiment/experiment.h"
#include "tools/experiment/sensitivity.h"
#include "tests/source_tree.h"
#include "tests/tools/test_files.h"
#include "tools/scenario/scenario_reader.h"

namespace vfsim {
namespace {

namespace fs = std::filesystem;



// A short stroke along a hard line: the drift off it is servo lag, which
// falls as the servo's bandwidth rises.
const char* kStroke =
    "duration_s: 4\n"
    "fixture: {units: [{kind: linear, frame: base, direction: [0, 1, 0]}]}\n"
    "control: {mode: none}\n"
    "hand:\n  script:\n    - stroke: {amplitude_mm: 60, speed_mps: 0.06}\n";

double MeanPosAt(const std::string& scenario, double bandwidth_hz, std::uint64_t seed) {
  const Scenario s = LoadScenario(scenario, "", {"servo.bandwidth_hz=" + ShortestDecimal(bandwidth_hz),
                                                  "seed=" + std::to_string(seed)});
  return RunInMemory(s, *LoadRobot(s)).metrics.mean_pos_mm();
}

// The run at 60 Hz is the data; the fit starts at 120 Hz and must come back
// to 60 within 2 % (the knob's range is 30 .. 200 Hz).
TEST(Calibrate, RecoversAKnobsValueFromARunMadeWithIt) {
  const std::string scenario = WriteTestFile("stroke.yaml", kStroke);
  const double known = 60;
  const double data = MeanPosAt(scenario, known, 1);
  ASSERT_LT(MeanPosAt(scenario, 120, 1), 0.8 * data) << "the metric must tell 60 Hz from 120 Hz";
  const std::string cal = WriteTestFile("recover.yaml",
                                "kind: calibration\nprotocol: free\nseeds: [1]\nbudget: {evaluations: 40, xtol: 0.0005}\n"
                                "knobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200, start: 120}\n"
                                "targets:\n  - {scenario: stroke.yaml, metric: mean_pos_mm, value: " +
                                    ShortestDecimal(data) + "}\n");
  const Calibration c = LoadCalibration(cal);
  std::ostringstream log;
  const CalibrationResult r = RunCalibration(c, 2, TestDir() + "/out", false, "test", log, nullptr);
  ASSERT_EQ(r.values.size(), 1u);
  std::printf("known %.3f Hz, recovered %.3f Hz after %d evaluations\n", known, r.values[0], r.evaluations);
  EXPECT_NEAR(r.values[0], known, 0.02 * known) << log.str();
  EXPECT_LT(r.objective, 1e-3);
  EXPECT_TRUE(fs::exists(TestDir() + "/out/fit.yaml"));
  EXPECT_TRUE(fs::exists(TestDir() + "/out/evaluations.csv"));
  EXPECT_TRUE(fs::exists(TestDir() + "/out/objective.png"));
  const YAML::Node fit = YAML::LoadFile(TestDir() + "/out/fit.yaml");
  EXPECT_NEAR(fit["shared"]["servo"]["bandwidth_hz"].as<double>(), r.values[0], 1e-9);
  EXPECT_EQ(fit["residuals"].size(), 1u);
}

std::string Refusal(const std::string& text) {
  WriteTestFile("stroke.yaml", kStroke);
  try {
    LoadCalibration(WriteTestFile("bad.yaml", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

const char* kTarget = "targets:\n  - {scenario: stroke.yaml, metric: mean_pos_mm, value: 1}\n";

TEST(Calibrate, RefusesBadFilesNamingFileLineKeyAndTheAllowedValues) {
  struct Case {
    std::string text, expect;
  } cases[] = {
      {"kind: calibration\nprotocol: lax\n", "bad.yaml:2: protocol: "},
      {"protocol: free\n" + std::string(kTarget), "bad.yaml:1: kind: missing: a file without `kind:` is a scenario"},
      {"kind: fit\nprotocol: free\n", "bad.yaml:1: kind: fit: this is a fit file, read by a scenario's"},
      {"kind: calibration\nprotocol: free\nknobs:\n  - {key: servo.bandwidth_hz, min: 200, max: 30}\n" + std::string(kTarget),
       "bad.yaml:4: knobs[0].max: not above min"},
      {"kind: calibration\nprotocol: free\nknobs:\n  - {key: servo.bandwith_hz, min: 30, max: 200}\n" + std::string(kTarget),
       "bad.yaml:4: knobs[0].key: 'servo.bandwith_hz' is not a number of the scenario format"},
      {"kind: calibration\nprotocol: free\nknobs:\n  - {key: servo.bandwidth_hz, min: 0.01, max: 200}\n" + std::string(kTarget),
       "bad.yaml:4: knobs[0].min: 0.01 is outside servo.bandwidth_hz's bounds (allowed: 0.1 .. 500 Hz)"},
      // The file's own keys through the schema: an unknown one, at any depth, with its line.
      {"kind: calibration\nprotocl: free\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n" + std::string(kTarget),
       "bad.yaml:2: protocl: unknown key"},
      {"kind: calibration\nprotocol: free\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200, strat: 40}\n" +
           std::string(kTarget),
       "bad.yaml:4: knobs[0].strat: unknown key"},
      {"kind: calibration\nprotocol: free\nbudget: {evaluations: 10, xtoll: 0.1}\n" + std::string(kTarget),
       "bad.yaml:3: budget.xtoll: unknown key"},
      // A fixed value within its field's bounds, a reading naming a field of the format.
      {"kind: calibration\nfixed:\n  - {key: loop.command_delay_steps, value: -1, basis: why}\n"
       "knobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n" + std::string(kTarget),
       "bad.yaml:3: fixed[0].value: -1 is outside loop.command_delay_steps's bounds"},
      {"kind: calibration\nreading:\n  - {key: control.manual_copling, value: per_block, basis: why}\n"
       "knobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n" + std::string(kTarget),
       "bad.yaml:3: reading[0].key: 'control.manual_copling' is not a field of the scenario format"},
      {"kind: calibration\nknobs:\n  - {key: control.c_V, min: 0, max: 0.2}\n" + std::string(kTarget),
       "bad.yaml:3: knobs[0].key: 'control.c_V' is not a robot, sensor or hand parameter"},
      {"kind: calibration\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200, shared: false}\n" + std::string(kTarget),
       "knobs[0].shared: a robot or sensor parameter must be shared"},
      {"kind: calibration\nknobs:\n  - {key: hand.effort.bias_N, min: 0, max: 12}\n" + std::string(kTarget),
       "knobs[0].min: bounds 0 .. 12 leave the documented human range (allowed: within 0 .. 8"},
      {"kind: calibration\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n"
       "targets:\n  - {scenario: stroke.yaml, metric: mean_pos_mm, value: 1}\n",
       ""},  // paper protocol, and stroke.yaml runs with mode none: accepted
      {"kind: calibration\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n"
       "targets:\n  - {scenario: stroke.yaml, metric: mean_pos_mm, value: 1}\n"
       "seeds: [1, -2]\n",
       "seeds: not a whole number 0 .. 2^53: -2"},
      {"kind: calibration\nprotocol: free\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n"
       "targets:\n  - {scenario: nowhere.yaml, value: 1}\n",
       "bad.yaml:6: targets[0].scenario: no such file"},
      {"kind: calibration\nprotocol: free\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n"
       "targets:\n  - {scenario: stroke.yaml, value: 1, paper: table1.none.pos_mm}\n",
       "give the target as value or as paper, one of them"},
      {"kind: calibration\nprotocol: free\npaper_values: " + vfsim::testing::SourceTree() + "/scenarios/paper/paper_values.yaml\n"
       "knobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n"
       "targets:\n  - {scenario: stroke.yaml, paper: table9.none.pos_mm}\n",
       "targets[0].paper: 'table9.none.pos_mm' is not a number"},
      {"kind: calibration\nprotocol: free\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n"
       "targets:\n  - {scenario: stroke.yaml, paper: table1.none.pos_mm}\n",
       "targets[0].paper: a paper key needs the file of the paper's values"},
      {"kind: calibration\nprotocol: free\npaper_values: nowhere.yaml\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n"
       "targets:\n  - {scenario: stroke.yaml, paper: table1.none.pos_mm}\n",
       "bad.yaml:3: paper_values: no such file"},
      {"kind: calibration\nprotocol: free\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n", "targets: none declared"},
      {"kind: calibration\nprotocol: free\nknobs: []\n" + std::string(kTarget), "knobs: none declared"},
      {"kind: calibration\nprotocol: free\nbudget: {evaluations: 0}\n", "budget.evaluations: 0 is out of range"},
      {"kind: calibration\nreading:\n  - {key: control.c_V, value: '0.1', basis: why}\n"
       "knobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n" + std::string(kTarget),
       "bad.yaml:3: reading[0].key: 'control.c_V': under the paper protocol a reading says how an equation is read"},
      {"kind: calibration\nreading:\n  - {key: control.manual_coupling, value: per_block}\n"
       "knobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n" + std::string(kTarget),
       "reading[0].basis: missing"},
      {"kind: calibration\nreading:\n  - {key: fixture.error_angle, value: third, basis: why}\n"
       "knobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n" + std::string(kTarget),
       "fixture.error_angle"},  // checked where every target's scenario is loaded with it
  };
  for (const Case& c : cases) {
    const std::string got = Refusal(c.text);
    if (c.expect.empty()) {
      EXPECT_EQ(got, "(accepted)") << c.text;
    } else {
      EXPECT_NE(got.find(c.expect), std::string::npos) << "got: " << got << "\nfor:\n" << c.text;
      EXPECT_NE(got.find("(allowed: "), std::string::npos) << got;
    }
  }
}

// A reading is applied to every run of the fit (here the half angle of Eq. 13
// on a tilting stroke: half the orientation error), and a fit whose values are
// all shared still names each experiment its targets come from, so that the
// scenarios can read it through `calibration: {file, experiment}`.
// The committed calibration files load through the declaration: every key
// known, every fixed and chosen value within its scenario field's bounds, and
// each names its knobs and targets.
TEST(Calibrate, EveryCommittedCalibrationFileLoads) {
  const std::string dir = vfsim::testing::SourceTree() + "/scenarios/paper/";
  for (const char* name : {"calibration.yaml", "calibration_ours.yaml", "crosscheck_table1.yaml",
                           "crosscheck_table2.yaml", "sensitivity.yaml"}) {
    SCOPED_TRACE(name);
    const Calibration c = LoadCalibration(dir + name);
    EXPECT_FALSE(c.targets.empty());
    EXPECT_FALSE(c.knobs.empty() && c.sensitivity.empty());
  }
  const Calibration paper = LoadCalibration(dir + "calibration.yaml");
  ASSERT_EQ(paper.knobs.size(), 2u);
  EXPECT_EQ(paper.knobs[0].key, "servo.integral_corner_hz");
  EXPECT_EQ(paper.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  ASSERT_EQ(paper.chosen.size(), 1u);
  EXPECT_EQ(paper.chosen[0].rows, (std::vector<std::string>{"none", "autonomous"}));
  EXPECT_EQ(paper.chosen[0].among.size(), 7u);
}

// The calibration file's documentation comes from the declaration it is
// read through: every top-level key LoadCalibration reads is a row.
TEST(Calibrate, TheFilesDocumentationHasEveryKeyItReads) {
  const FieldDoc doc = CalibrationSchema();
  for (const char* key : {"kind", "protocol", "algorithm", "budget.evaluations", "budget.xtol", "output", "seeds",
                          "reading", "fixed", "knobs", "chosen", "sensitivity", "paper_values", "targets", "checks"})
    EXPECT_NE(FieldAt(doc, key), nullptr) << key;
  const std::string md = SchemaMarkdown(doc);
  EXPECT_NE(md.find("| `knobs[i].min` |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `targets[i].paper` |"), std::string::npos) << md;
}

TEST(Calibrate, AReadingAppliesToEveryRunAndASharedFitNamesItsExperiments) {
  WriteTestFile("tilt.yaml",
                                             "duration_s: 3\n"
                                             "fixture: {units: [{kind: linear, frame: base, direction: [0, 1, 0]}]}\n"
                                             "control: {mode: none, c_V: 0.05, c_U_angular: 0.5}\n"
                                             "hand:\n  script:\n    - stroke: {amplitude_mm: 60, speed_mps: 0.06}\n");
  const auto calibration = [&](const std::string& reading) {
    return WriteTestFile("shared.yaml", "kind: calibration\nprotocol: free\nseeds: [1]\nbudget: {evaluations: 3}\n" +
                                            reading +
                                            "knobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200, start: 120}\n"
                                            "targets:\n  - {experiment: a, scenario: tilt.yaml, metric: mean_ori_deg, "
                                            "value: 1}\n");
  };
  std::ostringstream log;
  const CalibrationResult full =
      RunCalibration(LoadCalibration(calibration("")), 2, TestDir() + "/full", false, "test", log, nullptr);
  const CalibrationResult half =
      RunCalibration(LoadCalibration(calibration("reading:\n  - {key: fixture.error_angle, value: half, basis: Eq. 13}\n")),
                     2, TestDir() + "/half", false, "test", log, nullptr);
  ASSERT_EQ(full.targets.size(), 1u);
  ASSERT_EQ(half.targets.size(), 1u);
  ASSERT_GT(full.targets[0].sim, 0);
  // The orientation the fit ends at, measured at half the angle (the servo
  // hardly moves it: the tool tilts with the hand's moments).
  std::printf("mean orientation error at the fit: full angle %.5f deg, half %.5f deg\n", full.targets[0].sim,
              half.targets[0].sim);
  EXPECT_LT(half.targets[0].sim, 0.75 * full.targets[0].sim);
  const YAML::Node fit = YAML::LoadFile(TestDir() + "/half/fit.yaml");
  EXPECT_TRUE(fit["experiments"]["a"].IsMap()) << "the experiment of a shared-only fit is named";
}

// The paper protocol fits on uncompensated rows only.
TEST(Calibrate, ThePaperProtocolRefusesATargetRunWithCompensation) {
  WriteTestFile("manual.yaml",
        "duration_s: 4\nfixture: {units: [{kind: linear, frame: base, direction: [0, 1, 0]}]}\n"
        "control: {mode: manual}\nhand:\n  script:\n    - stroke: {amplitude_mm: 60, speed_mps: 0.06}\n");
  const std::string again = Refusal(
      "kind: calibration\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n"
      "targets:\n  - {scenario: manual.yaml, metric: mean_pos_mm, value: 1}\n");
  EXPECT_NE(again.find("bad.yaml:5: targets[0]: "), std::string::npos) << again;
  EXPECT_NE(again.find("control.mode is manual; the paper protocol fits only on the rows without compensation"),
            std::string::npos)
      << again;
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// A fitted value within 2 % of its range of a bound is flagged: the model
// could not reach the data inside the range.
TEST(Calibrate, AValueAtItsBoundIsFlagged) {
  CalibrationKnob k;
  k.lo = 30, k.hi = 230;  // 2 % of the range: 4
  EXPECT_EQ(AtBound(k, 30), "min");
  EXPECT_EQ(AtBound(k, 33.9), "min");
  EXPECT_EQ(AtBound(k, 34.1), "");
  EXPECT_EQ(AtBound(k, 130), "");
  EXPECT_EQ(AtBound(k, 226.1), "max");
  EXPECT_EQ(AtBound(k, 230), "max");
}

// The data made at 60 Hz, the knob's range 90 .. 200 Hz: the fit can only end
// at 90, and fit.yaml says so.
TEST(Calibrate, AFitThatCannotReachItsDataEndsAtTheBoundAndSaysSo) {
  const std::string scenario = WriteTestFile("stroke.yaml", kStroke);
  const double data = MeanPosAt(scenario, 60, 1);
  const std::string cal = WriteTestFile("stuck.yaml",
                                        "kind: calibration\nprotocol: free\nseeds: [1]\nbudget: {evaluations: 12, xtol: 0.001}\n"
                                        "knobs:\n  - {key: servo.bandwidth_hz, min: 90, max: 200, start: 150}\n"
                                        "targets:\n  - {scenario: stroke.yaml, metric: mean_pos_mm, value: " +
                                            ShortestDecimal(data) + "}\n");
  std::ostringstream log;
  const CalibrationResult r = RunCalibration(LoadCalibration(cal), 2, TestDir() + "/out", false, "test", log, nullptr);
  ASSERT_EQ(r.at_bound.size(), 1u);
  EXPECT_EQ(r.at_bound[0], "min") << "fitted " << r.values[0];
  const YAML::Node fit = YAML::LoadFile(TestDir() + "/out/fit.yaml");
  EXPECT_EQ(fit["parameters"][0]["at_bound"].as<std::string>(), "min");
  EXPECT_NE(log.str().find("AT ITS BOUND (min)"), std::string::npos) << log.str();
  // Held there by the data, not left there: 101 Hz moves the drift by more
  // than 1 %, and the file and the log say the rows cannot be reached.
  ASSERT_EQ(r.bound_effect.size(), 1u);
  EXPECT_GE(r.bound_effect[0], kUnidentifiedAtBound);
  EXPECT_GE(fit["parameters"][0]["moves_targets_by"].as<double>(), kUnidentifiedAtBound);
  EXPECT_NE(log.str().find("cannot reach these rows"), std::string::npos) << log.str();
}

// A value at its bound is either held there by the rows or left there by
// them. On a hard line the stroke's drift is the servo's lag: it moves with
// the bandwidth (30 -> 47 Hz) and not at all with the hand's orientation
// perception threshold (10 -> 9.1 deg), since nothing turns the tool.
TEST(Calibrate, AProbeInwardTellsAValueHeldAtItsBoundFromOneTheRowsIgnore) {
  WriteTestFile("stroke.yaml", kStroke);
  const Calibration c = LoadCalibration(WriteTestFile(
      "probe.yaml",
      "kind: calibration\nprotocol: free\nseeds: [1]\n"
      "knobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 200}\n"
      "  - {key: hand.perception.threshold_deg, min: 1, max: 10}\n"
      "targets:\n  - {scenario: stroke.yaml, metric: mean_pos_mm, value: 1}\n"));
  const std::vector<double> e = BoundEffects(c, {30, 10}, {"min", "max"}, 2, nullptr);
  ASSERT_EQ(e.size(), 2u);
  std::printf("a tenth inward: bandwidth moves the drift by %.4f, the threshold by %.6f\n", e[0], e[1]);
  EXPECT_GT(e[0], 0.05);
  EXPECT_LT(e[1], kUnidentifiedAtBound);
  EXPECT_EQ(BoundEffects(c, {30, 10}, {"", "max"}, 2, nullptr)[0], -1) << "not at a bound: not probed";
  // An integer knob whose tenth of a range rounds to nothing (0..4 steps of
  // delay: 0.4) is probed one whole step in, not at its own value (which
  // would read as exactly 0, unidentified).
  const Calibration d = LoadCalibration(WriteTestFile(
      "probe_int.yaml",
      "kind: calibration\nprotocol: free\nseeds: [1]\n"
      "knobs:\n  - {key: loop.command_delay_steps, min: 0, max: 4, integer: true}\n"
      "targets:\n  - {scenario: stroke.yaml, metric: mean_pos_mm, value: 1}\n"));
  const double delay = BoundEffects(d, {0}, {"min"}, 2, nullptr)[0];
  std::printf("one step of delay in from 0 moves the drift by %.6f\n", delay);
  EXPECT_GT(delay, 0);
}

// The sensitivity of one cell to one knob is the central difference of the
// two runs at v (1 +- 10 %), seeds held: computed here from two separate runs.
TEST(Calibrate, TheSensitivityOfACellIsTheCentralDifferenceOfTwoSeparateRuns) {
  const std::string scenario = WriteTestFile("stroke.yaml", kStroke);
  const double v = 50;  // the servo's default bandwidth
  const double lo = MeanPosAt(scenario, 0.9 * v, 1), hi = MeanPosAt(scenario, 1.1 * v, 1);
  const double expected = std::log(hi / lo) / std::log(1.1 / 0.9);
  ASSERT_GT(std::abs(expected), 0.1) << "the cell must depend on the knob";
  const std::string cal = WriteTestFile("sens.yaml",
                                        "kind: calibration\nprotocol: free\nseeds: [1]\nknobs: []\n"
                                        "sensitivity:\n  - {key: servo.bandwidth_hz}\n"
                                        "  - {key: servo.velocity_scale_error}\n"
                                        "targets:\n  - {scenario: stroke.yaml, metric: mean_pos_mm, value: 1}\n");
  std::ostringstream log;
  const CalibrationResult r = RunCalibration(LoadCalibration(cal), 2, TestDir() + "/out", false, "test", log, nullptr);
  ASSERT_EQ(r.sensitivity.size(), 2u);
  const SensitivityCell& s = r.sensitivity[0];
  EXPECT_EQ(s.key, "servo.bandwidth_hz");
  EXPECT_EQ(s.value, v);
  EXPECT_NEAR(s.cell_minus, lo, 1e-12);
  EXPECT_NEAR(s.cell_plus, hi, 1e-12);
  EXPECT_NEAR(s.elasticity, expected, 1e-9);
  EXPECT_EQ(s.how, "central");
  // 0 as given and no absolute step: not measured, and said so.
  EXPECT_EQ(r.sensitivity[1].how, "n/a: 0 here");
  EXPECT_TRUE(std::filesystem::exists(TestDir() + "/out/sensitivity.csv"));
  EXPECT_TRUE(std::filesystem::exists(TestDir() + "/out/sensitivity.png"));
  EXPECT_EQ(YAML::LoadFile(TestDir() + "/out/fit.yaml")["sensitivity"].size(), 2u);
}

}  // namespace
}  // namespace vfsim
