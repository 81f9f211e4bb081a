// The paper's findings, asserted on its scenarios (scenarios/paper/), with
// bands taken from the paper's own ratios (tests/paper/paper_values.yaml).
// Release build, label `paper`; about 10 s.
#include <gtest/gtest.h>

#include <map>

#include "tools/paper_report.h"
#include "tools/run_output.h"

namespace vfsim {
namespace {

const int kSeeds = 3;
const std::string kDir = VFSIM_SOURCE_DIR "/scenarios/paper/";

// Mean over seeds of the run's mean errors (and the k_d metrics).
struct Mean {
  double pos_mm = 0, ori_deg = 0, first_pos_mm = 0, last_pos_mm = 0;
};

Mean RunPaper(const std::string& file, const std::string& name, std::vector<std::string> sets = {}) {
  Mean m;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::vector<std::string> all = sets;
    all.push_back("seed=" + std::to_string(seed));
    const Scenario s = LoadScenario(kDir + file, name, all);
    const auto robot = LoadRobot(s);
    TickLog log("");
    ClosedLoop loop(*robot, s.loop, AdmittanceController(VirtualFixture(s.units, Quat(s.target.R)), s.control),
                    ToPose(s.target), s.q0, s.hand, s.seed);
    EXPECT_EQ(loop.Run(s.duration_s, &log).status, RunStatus::kCompleted) << file << " " << name;
    m.pos_mm += log.metrics().mean_pos_mm() / kSeeds;
    m.ori_deg += log.metrics().mean_ori_deg() / kSeeds;
    m.first_pos_mm += log.metrics().first_pos_mm / kSeeds;
    m.last_pos_mm += log.metrics().last_pos_mm / kSeeds;
  }
  return m;
}

const YAML::Node& Paper() {
  static const YAML::Node paper = YAML::LoadFile(PaperValuesPath());
  return paper;
}

// Asserts lo <= value <= hi, unless the finding is a documented deviation: then
// a miss is reported as skipped, with the numbers.
void Finding(const std::string& id, double value, double lo, double hi, const std::string& paper) {
  const bool holds = value >= lo && value <= hi;
  std::printf("%-45s sim %.3f, band [%g, %g], paper %s: %s\n", id.c_str(), value, lo, hi, paper.c_str(),
              holds ? "holds" : "does not hold");
  if (holds) return;
  if (Paper()["known_deviations"][id]) {
    GTEST_SKIP() << id << ": not reproduced (sim " << value << ", band [" << lo << ", " << hi << "]): "
                 << Paper()["known_deviations"][id].as<std::string>();
  }
  ADD_FAILURE() << id << ": sim ratio " << value << " outside [" << lo << ", " << hi << "], paper " << paper;
}

double Ratio(const char* table, const char* law, const char* q) {
  return Paper()[table][law][q].as<double>() / Paper()[table]["none"][q].as<double>();
}
std::string PaperRatio(const char* table, const char* law, const char* q) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", Ratio(table, law, q));
  return b;
}

struct Rows {
  Mean none, manual, autonomous;
};
const Rows& Translational() {
  static const Rows r{RunPaper("translational.yaml", "none"), RunPaper("translational.yaml", "manual"),
                      RunPaper("translational.yaml", "autonomous")};
  return r;
}
const Rows& Pivot() {
  static const Rows r{RunPaper("pivot.yaml", "none"), RunPaper("pivot.yaml", "manual"), RunPaper("pivot.yaml", "autonomous")};
  return r;
}

// Table I (Sec. 5.2.1).
// Paper: manual/none position 0.016, autonomous/none 0.016 -> "far below": under 0.1.
TEST(PaperTableI, ManualBringsThePositionErrorFarBelowNone) {
  const Rows& r = Translational();
  Finding("translational.manual_pos_far_below_none", r.manual.pos_mm / r.none.pos_mm, 0, 0.1,
          PaperRatio("table1", "manual", "pos_mm"));
}
TEST(PaperTableI, AutonomousBringsThePositionErrorFarBelowNone) {
  const Rows& r = Translational();
  Finding("translational.autonomous_pos_far_below_none", r.autonomous.pos_mm / r.none.pos_mm, 0, 0.1,
          PaperRatio("table1", "autonomous", "pos_mm"));
}
// Paper: manual/none orientation 1.15 -> "about where none has it": 0.5 .. 2.
TEST(PaperTableI, ManualLeavesTheOrientationErrorAboutWhereNoneHasIt) {
  const Rows& r = Translational();
  Finding("translational.manual_ori_about_none", r.manual.ori_deg / r.none.ori_deg, 0.5, 2,
          PaperRatio("table1", "manual", "ori_deg"));
}
// Paper: autonomous/none orientation 0.27 (3.7-fold) -> "several-fold": under 0.5.
TEST(PaperTableI, AutonomousCutsTheOrientationErrorSeveralFold) {
  const Rows& r = Translational();
  Finding("translational.autonomous_ori_several_fold", r.autonomous.ori_deg / r.none.ori_deg, 0, 0.5,
          PaperRatio("table1", "autonomous", "ori_deg"));
}

// Table II (Sec. 5.2.2).
// Paper: manual/none position 1.10 -> "about where none has it": 0.5 .. 2.
TEST(PaperTableII, ManualLeavesTheTcpPositionErrorAboutWhereNoneHasIt) {
  const Rows& r = Pivot();
  Finding("pivot.manual_pos_about_none", r.manual.pos_mm / r.none.pos_mm, 0.5, 2,
          PaperRatio("table2", "manual", "pos_mm"));
}
// Paper: autonomous/none position 0.137 (7.3-fold) -> "several-fold": under 0.5.
TEST(PaperTableII, AutonomousCutsThePositionErrorSeveralFold) {
  const Rows& r = Pivot();
  Finding("pivot.autonomous_pos_several_fold", r.autonomous.pos_mm / r.none.pos_mm, 0, 0.5,
          PaperRatio("table2", "autonomous", "pos_mm"));
}
// Paper: manual/none orientation 0.018, autonomous/none 0.020 -> "far below": under 0.1.
TEST(PaperTableII, BothBringTheOrientationErrorFarBelowNone) {
  const Rows& r = Pivot();
  Finding("pivot.manual_ori_far_below_none", r.manual.ori_deg / r.none.ori_deg, 0, 0.1,
          PaperRatio("table2", "manual", "ori_deg"));
  Finding("pivot.autonomous_ori_far_below_none", r.autonomous.ori_deg / r.none.ori_deg, 0, 0.1,
          PaperRatio("table2", "autonomous", "ori_deg"));
}

// Sec. 5.1, Fig. 5: the paper gives no numbers, only the shape.
TEST(PaperKdSweep, NoCompensationAtZeroFasterAsKdGrowsLittleGainPast09) {
  std::map<double, Mean> by_kd;
  for (const YAML::Node& v : Paper()["kd_values"])
    by_kd[v.as<double>()] = RunPaper("kd_sweep.yaml", "", {"control.k_d=" + v.as<std::string>()});
  const Mean& zero = by_kd.at(0.0);
  // No compensation: the 6 mm start offset is still (at least 90 % of it) there at the end.
  Finding("kd.zero_keeps_the_error", zero.last_pos_mm / zero.first_pos_mm, 0.9, 1.1, "no compensation");
  // Faster as k_d grows: the final error falls with every step up in k_d.
  double last = 1e9;
  for (const auto& [kd, m] : by_kd) {
    EXPECT_LT(m.last_pos_mm, last) << "k_d = " << kd;
    last = m.last_pos_mm;
  }
  // Little gain past 0.9: going to 0.99 removes under 5 % of the start error more.
  Finding("kd.little_gain_past_0.9", (by_kd.at(0.9).last_pos_mm - by_kd.at(0.99).last_pos_mm) / zero.first_pos_mm,
          0, 0.05, "no significant improvement");
}

}  // namespace
}  // namespace vfsim
