// ticks.csv's columns, declared once: each group's names, unit, meaning and
// how its values come from a tick. The CSV header, the values written and
// read, Python's column list and the documentation's table all come from
// this list.
#pragma once

#include <string>
#include <vector>

#include "sim/closed_loop.h"

namespace vfsim {

struct TickColumnGroup {
  std::vector<std::string> names;  // the columns, in order; empty: one per joint (TickLayout)
  const char* shown;               // in the docs: "p_tcp_*", or the name
  const char* unit;
  const char* meaning;
  // Writes the group's values of the tick at out (one per joint: the arm's).
  void (*values)(const TickRecord& r, double* out);
};

// Every group, in the order of ticks.csv.
const std::vector<TickColumnGroup>& TickColumnGroups();

// The columns of one arm's ticks.csv: the per-joint group has a column per
// joint, `q_` and the joint's name in lower case (q_s1 … q_w2 for the PA10).
class TickLayout {
 public:
  explicit TickLayout(const std::vector<std::string>& joints = RobotNames{}.joints);
  // The columns' names in order, and their number.
  const std::vector<std::string>& names() const { return names_; }
  int count() const { return static_cast<int>(names_.size()); }
  // ticks.csv's first line, with its newline.
  const std::string& header() const { return header_; }
  // A tick's values in the columns' order (count() of them): `mode` as its
  // ActiveLaw value (ticks.csv writes its name), `saturated` 0 or 1.
  void Values(const TickRecord& r, double* out) const;

 private:
  std::vector<std::string> names_;
  std::string header_;
  int joints_;
};
// The columns as a Markdown table (scenarios/README.md's, `vfsim schema --ticks`).
std::string TickColumnsMarkdown();

}  // namespace vfsim
