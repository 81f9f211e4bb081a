// The paper's published numbers (scenarios/paper/paper_values.yaml), read
// once, strictly: Tables I and II, the k_d values of Fig. 5, the gains of
// Sec. 5, and the findings argued not to be reproducible (`deviations`).
// The reproduction, its report, the paper tests and the calibration's
// `paper:` targets all read them through ReadPaperValues.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vfsim {

struct PaperCell {
  double pos_mm = 0, ori_deg = 0;  // Eq. (19)'s means
};

struct PaperValues {
  std::string path;
  std::map<std::string, PaperCell> table1, table2;  // by law: none, manual, autonomous
  std::vector<std::string> kd_values;               // as written: the sweep's values and the report's rows
  double k_d = 0, k_V = 0;                          // Sec. 5's gains
  std::map<std::string, std::string> deviations;    // finding id -> the argument

  // "table1" or "table2" (std::out_of_range otherwise).
  const std::map<std::string, PaperCell>& Table(const std::string& name) const;
  // A dotted key, "table1.none.pos_mm"; nothing if there is no such value.
  std::optional<double> Value(const std::string& dotted) const;
  bool Deviates(const std::string& finding_id) const { return deviations.count(finding_id) > 0; }
};

// InputError naming file:line and key for anything missing, unknown or not
// a number; the file must say `kind: paper_values`.
PaperValues ReadPaperValues(const std::string& path);

// The file's fields, for the documentation (`vfsim schema --kind
// paper_values`): the declaration ReadPaperValues reads through.
struct FieldDoc;
FieldDoc PaperValuesSchema();

// The checkout's copy: scenarios/paper/paper_values.yaml.
std::string PaperValuesPath();

}  // namespace vfsim
