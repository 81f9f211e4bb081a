// The paper's findings and their bands.
#include "tools/paper/paper_findings.h"

#include <cstdio>

namespace vfsim {

namespace {

std::string Fmt3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

std::vector<Finding> PaperFindings(const PaperSim& sim, const YAML::Node& paper) {
  std::vector<Finding> out;
  const auto add = [&](std::string id, std::string section, std::string claim, double value, double lo, double hi,
                       std::string paper_measure) {
    out.push_back({std::move(id), std::move(section), std::move(claim), value, lo, hi, std::move(paper_measure),
                   value >= lo && value <= hi});
  };
  // A ratio to the uncompensated row, sim and paper.
  const auto ratio = [&](const char* table, const char* experiment, const char* law, bool pos, std::string id,
                         std::string section, std::string claim, double lo, double hi) {
    if (!sim.tables.count(experiment)) return;
    const auto& rows = sim.tables.at(experiment);
    const double s = pos ? rows.at(law).pos_mm / rows.at("none").pos_mm : rows.at(law).ori_deg / rows.at("none").ori_deg;
    const char* q = pos ? "pos_mm" : "ori_deg";
    const double p = paper[table][law][q].as<double>() / paper[table]["none"][q].as<double>();
    add(std::move(id), std::move(section), std::move(claim), s, lo, hi, Fmt3(p));
  };
  // Bands from the paper's ratios: "far below" under 0.1 (paper 0.016-0.020),
  // "several-fold" under 0.5 (paper 0.14-0.27), "about where none has it"
  // 0.5 .. 2 (paper 1.10-1.15).
  struct RatioFinding {
    const char *table, *experiment, *law;
    bool pos;
    const char *id, *section, *claim;
    double lo, hi;
  };
  static const RatioFinding kRatios[] = {
      {"table1", "translational", "manual", true, "translational.manual_pos_far_below_none", "5.2.1, Table I",
       "manual compensation brings the position error far below none's", 0, 0.1},
      {"table1", "translational", "autonomous", true, "translational.autonomous_pos_far_below_none", "5.2.1, Table I",
       "so does autonomous compensation, to the same order as manual", 0, 0.1},
      {"table1", "translational", "manual", false, "translational.manual_ori_about_none", "5.2.1, Table I",
       "manual compensation leaves the orientation error about where none has it", 0.5, 2},
      {"table1", "translational", "autonomous", false, "translational.autonomous_ori_several_fold", "5.2.1, Table I",
       "autonomous compensation cuts the orientation error several-fold", 0, 0.5},
      {"table2", "pivot", "manual", true, "pivot.manual_pos_about_none", "5.2.2, Table II",
       "in the pivot, manual compensation leaves the position error about where none has it", 0.5, 2},
      {"table2", "pivot", "autonomous", true, "pivot.autonomous_pos_several_fold", "5.2.2, Table II",
       "autonomous compensation cuts the pivot's position error several-fold", 0, 0.5},
      {"table2", "pivot", "manual", false, "pivot.manual_ori_far_below_none", "5.2.2, Table II",
       "manual compensation brings the pivot's orientation error far below none's", 0, 0.1},
      {"table2", "pivot", "autonomous", false, "pivot.autonomous_ori_far_below_none", "5.2.2, Table II",
       "so does autonomous compensation", 0, 0.1},
  };
  for (const RatioFinding& f : kRatios) ratio(f.table, f.experiment, f.law, f.pos, f.id, f.section, f.claim, f.lo, f.hi);
  if (!sim.kd_first_last_mm.empty() && sim.kd_first_last_mm.count(0.0)) {
    const auto& kd = sim.kd_first_last_mm;
    const auto [first0, last0] = kd.at(0.0);
    add("kd.zero_keeps_the_error", "5.1, Fig. 5", "no compensation at k_d = 0: the 6 mm offset stays (final / first)",
        last0 / first0, 0.9, 1.1, "no compensation");
    int rises = 0;
    double last = 1e300;
    for (const auto& [k, fl] : kd) {
      rises += fl.second >= last;
      last = fl.second;
    }
    add("kd.faster_as_kd_grows", "5.1, Fig. 5", "a larger k_d compensates faster: steps up in k_d whose final error does not fall",
        rises, 0, 0, "faster with every increase");
    if (kd.count(0.9) && kd.count(0.99))
      add("kd.little_gain_past_0.9", "5.1, Fig. 5",
          "little gain past k_d = 0.9: what 0.99 removes more, as a share of the start error",
          (kd.at(0.9).second - kd.at(0.99).second) / first0, 0, 0.05, "no significant improvement");
  }
  if (sim.far_target_travel_mm >= 0)
    add("sec6.far_target_waits", "6", "a far target under manual or combined, nobody pushing: the robot waits (TCP travel, mm)",
        sim.far_target_travel_mm, 0, 0.1, "the robot waits until the user compensates");
  return out;
}

}  // namespace vfsim
