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
  std::vector<std::string> names;  // the columns, in order
  const char* shown;               // in the docs: "p_tcp_*", or the name
  const char* unit;
  const char* meaning;
  // Writes names.size() values of the tick at out.
  void (*values)(const TickRecord& r, double* out);
};

// Every group, in the order of ticks.csv.
const std::vector<TickColumnGroup>& TickColumnGroups();
// The columns' names in order, and their number.
const std::vector<std::string>& TickColumnNames();
int TickColumnCount();
// ticks.csv's first line, with its newline.
const std::string& TickHeader();
// A tick's values in the columns' order (TickColumnCount() of them): `mode`
// as its ActiveLaw value (ticks.csv writes its name), `saturated` 0 or 1.
void TickValues(const TickRecord& r, double* out);
// The columns as a Markdown table (scenarios/README.md's, `vfsim schema --ticks`).
std::string TickColumnsMarkdown();

}  // namespace vfsim
