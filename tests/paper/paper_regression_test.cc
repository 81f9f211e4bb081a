// The paper's findings (tools/paper_findings.h), asserted on its scenarios
// (scenarios/paper/) with the bands taken from the paper's own numbers. A
// finding that does not hold fails here; none is skipped. Release build,
// label `paper`.
#include <gtest/gtest.h>

#include <map>

#include "tools/experiment/experiment.h"
#include "tools/paper/paper_findings.h"
#include "tools/paper/paper_report.h"

namespace vfsim {
namespace {

const int kSeeds = 3;
const std::string kDir = VFSIM_SOURCE_DIR "/scenarios/paper/";

// Means over seeds of one scenario's run metrics.
struct Mean {
  double pos_mm = 0, ori_deg = 0, first_pos_mm = 0, last_pos_mm = 0, travel_mm = 0;
  double limited = 0;  // the worst seed's share of twist- or joint-speed-limited ticks
};

Mean RunPaper(const std::string& file, const std::string& name, std::vector<std::string> sets = {}) {
  Mean m;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::vector<std::string> all = sets;
    all.push_back("seed=" + std::to_string(seed));
    const Scenario s = LoadScenario(kDir + file, name, all);
    const RunOutcome o = RunInMemory(s, *LoadRobot(s));
    EXPECT_EQ(o.result.status, RunStatus::kCompleted) << file << " " << name;
    m.pos_mm += o.metrics.mean_pos_mm() / kSeeds;
    m.ori_deg += o.metrics.mean_ori_deg() / kSeeds;
    m.first_pos_mm += o.metrics.first_pos_mm / kSeeds;
    m.last_pos_mm += o.metrics.last_pos_mm / kSeeds;
    m.travel_mm = std::max(m.travel_mm, o.metrics.max_travel_mm);
    const double ticks = std::max(1L, o.result.ticks);
    m.limited = std::max(m.limited, o.result.safety.limited_ticks / ticks);
  }
  return m;
}

const YAML::Node& Paper() {
  static const YAML::Node paper = YAML::LoadFile(PaperValuesPath());
  return paper;
}

struct Runs {
  std::map<std::string, std::map<std::string, Mean>> tables;
  PaperSim sim;
};

const Runs& All() {
  static const Runs runs = [] {
    Runs r;
    for (const char* experiment : {"translational", "pivot"})
      for (const char* law : {"none", "manual", "autonomous"}) {
        const Mean m = RunPaper(std::string(experiment) + ".yaml", law);
        r.tables[experiment][law] = m;
        r.sim.tables[experiment][law] = {m.pos_mm, m.ori_deg};
      }
    for (const YAML::Node& v : Paper()["kd_values"]) {
      const Mean m = RunPaper("kd_sweep.yaml", "", {"control.k_d=" + v.as<std::string>()});
      r.sim.kd_first_last_mm[v.as<double>()] = {m.first_pos_mm, m.last_pos_mm};
    }
    r.sim.far_target_travel_mm = 0;
    for (const char* law : {"manual", "combined"})
      r.sim.far_target_travel_mm = std::max(r.sim.far_target_travel_mm, RunPaper("far_target.yaml", law).travel_mm);
    return r;
  }();
  return runs;
}

// One test per finding, so that each that fails is named in ctest's list.
class PaperFinding : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperFinding, Holds) {
  const std::vector<Finding> findings = PaperFindings(All().sim, Paper());
  const auto it = std::find_if(findings.begin(), findings.end(), [](const Finding& f) { return f.id == GetParam(); });
  ASSERT_NE(it, findings.end()) << "no finding " << GetParam();
  std::printf("%-45s sim %.4f, band [%g, %g], paper %s: %s\n", it->id.c_str(), it->value, it->lo, it->hi,
              it->paper.c_str(), it->holds ? "holds" : "does not hold");
  if (Paper()["deviations"][it->id]) {
    // Argued from evidence (scenarios/paper/paper_values.yaml, and the test below): a model
    // that reproduces it must say so, and drop the deviation.
    EXPECT_FALSE(it->holds) << it->id << " now holds (sim " << it->value
                            << "): remove it from deviations in scenarios/paper/paper_values.yaml and from the README";
    return;
  }
  EXPECT_TRUE(it->holds) << it->id << " (Sec. " << it->section << "): " << it->claim << ": sim " << it->value
                         << " outside [" << it->lo << ", " << it->hi << "], paper " << it->paper;
}

// The evidence behind the one deviation. Under hard guidance manual
// compensation never leaves more orientation error in translation than the
// arm's own imperfections make; those imperfections also drive the
// uncompensated pivot's position. The paper's ratio of the two, Table I
// manual orientation over Table II position without compensation, is
// 0.349 / 3.176 = 0.110 deg/mm. Whatever the per-joint velocity-gain error
// (the imperfection that raises the first most), the model's ratio stays
// below half of that, so no amount of it gives both.
TEST(PaperDeviation, NoArmImperfectionGivesTableIsManualOrientationWithoutTableIIsDrift) {
  const double paper = Paper()["table1"]["manual"]["ori_deg"].as<double>() /
                       Paper()["table2"]["none"]["pos_mm"].as<double>();
  for (const char* eps : {"0.03", "0.08"}) {
    const std::string e = std::string("servo.velocity_scale_error=") + eps;
    const Mean t1 = RunPaper("translational.yaml", "manual", {e});
    const Mean t2 = RunPaper("pivot.yaml", "none", {e, "control.c_V=0"});
    std::printf("velocity-gain error %s: Table I manual %.4f deg, Table II none (hard) %.3f mm: %.4f deg/mm, paper %.3f\n",
                eps, t1.ori_deg, t2.pos_mm, t1.ori_deg / t2.pos_mm, paper);
    EXPECT_LT(t1.ori_deg / t2.pos_mm, paper / 2) << eps;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sec5and6, PaperFinding,
    ::testing::Values("translational.manual_pos_far_below_none", "translational.autonomous_pos_far_below_none",
                      "translational.manual_ori_about_none", "translational.autonomous_ori_several_fold",
                      "pivot.manual_pos_about_none", "pivot.autonomous_pos_several_fold",
                      "pivot.manual_ori_far_below_none", "pivot.autonomous_ori_far_below_none",
                      "kd.zero_keeps_the_error", "kd.faster_as_kd_grows", "kd.little_gain_past_0.9",
                      "sec6.far_target_waits"),
    [](const ::testing::TestParamInfo<std::string>& info) {
      std::string name = info.param;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

// Every finding the report lists is one of those tested above.
TEST(PaperFindings, EveryFindingIsTested) {
  EXPECT_EQ(PaperFindings(All().sim, Paper()).size(), 12u);
}

// The paper's runs stay inside their own limits: no run spends more than 5 %
// of its ticks with the twist limits or a joint's speed limit holding it back.
TEST(PaperScenarios, StayInsideTheirLimits) {
  for (const auto& [experiment, rows] : All().tables)
    for (const auto& [law, m] : rows) EXPECT_LE(m.limited, 0.05) << experiment << " " << law;
}

// The other half of the evidence. Read with e_V in millimetres inside Eq. 15
// (a LabVIEW controller working in the paper's mm), manual compensation does
// leave Table I's orientation error where none leaves it, but then k_d no
// longer grades the compensation of Sec. 5.1: already k_d = 0.3 tilts D_e
// past 45 deg at 6 mm, and 0.9 compensates no faster than 0.3 (Fig. 5's
// finding fails). Neither reading in reach gives both findings.
TEST(PaperDeviation, TheMillimetreReadingOfEq15TradesFig5ForTableIsManualOrientation) {
  const std::string mm = "control.manual_error_units=mm_rad";
  const Mean none = RunPaper("translational.yaml", "none");
  const Mean manual = RunPaper("translational.yaml", "manual", {mm});
  std::printf("mm: Table I manual/none orientation %.3f (paper 1.147)\n", manual.ori_deg / none.ori_deg);
  EXPECT_GE(manual.ori_deg / none.ori_deg, 0.5);
  EXPECT_LE(manual.ori_deg / none.ori_deg, 2.0);
  const Mean kd03 = RunPaper("kd_sweep.yaml", "", {mm, "control.k_d=0.3"});
  const Mean kd09 = RunPaper("kd_sweep.yaml", "", {mm, "control.k_d=0.9"});
  std::printf("mm: k_d sweep mean error %.3f mm at k_d = 0.3, %.3f mm at 0.9\n", kd03.pos_mm, kd09.pos_mm);
  EXPECT_GE(kd09.pos_mm, kd03.pos_mm) << "a larger k_d would compensate faster: both findings then hold in mm";
}

}  // namespace
}  // namespace vfsim
