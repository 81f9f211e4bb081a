// The paper's qualitative findings (Sec. 5-6), each as a ratio or a measure
// with the band that says it holds, taken from the paper's own numbers
// (scenarios use scenarios/paper/paper_values.yaml). Defined once: REPORT.md
// lists each as held or not held, and tests/paper asserts each.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

namespace vfsim {

struct PaperCell {
  double pos_mm = 0, ori_deg = 0;  // means over seeds of each run's mean error
};

// What the simulation gave, means over seeds.
struct PaperSim {
  // "translational" / "pivot" -> "none" / "manual" / "autonomous".
  std::map<std::string, std::map<std::string, PaperCell>> tables;
  // k_d -> the first and the last position error of the k_d sweep.
  std::map<double, std::pair<double, double>> kd_first_last_mm;
  // Sec. 6: the farthest the TCP travelled in the far-target runs (manual
  // and combined, nobody pushing); negative: not run.
  double far_target_travel_mm = -1;
};

struct Finding {
  std::string id;       // e.g. translational.manual_pos_far_below_none
  std::string section;  // where the paper says it
  std::string claim;    // what it says, in words
  double value = 0;     // the simulation's measure
  double lo = 0, hi = 0;
  std::string paper;    // the paper's own measure, or its words
  bool holds = false;
};

// Every finding whose inputs `sim` has, in the paper's order.
std::vector<Finding> PaperFindings(const PaperSim& sim, const YAML::Node& paper);

}  // namespace vfsim
