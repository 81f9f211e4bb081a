// The formats' declarations, by name.
#include "tools/experiment/file_formats.h"

#include "tools/experiment/calibration_file.h"
#include "tools/experiment/study.h"
#include "tools/experiment/summary.h"
#include "tools/scenario/fit_file.h"
#include "tools/scenario/paper_values.h"
#include "tools/scenario/scenario_schema.h"

namespace vfsim {

const std::vector<std::string>& SchemaKinds() {
  static const std::vector<std::string> kinds = {"scenario", "calibration", "fit", "paper_values", "summary", "study"};
  return kinds;
}

FieldDoc FormatSchema(const std::string& kind) {
  if (kind == "scenario") return ScenarioSchema();
  if (kind == "calibration") return CalibrationSchema();
  if (kind == "fit") return FitSchema();
  if (kind == "paper_values") return PaperValuesSchema();
  if (kind == "summary") return SummarySchema();
  if (kind == "study") return StudySchema();
  std::string allowed;
  for (const std::string& k : SchemaKinds()) allowed += (allowed.empty() ? "" : ", ") + k;
  throw InputError("--kind " + kind + ": no such format (allowed: " + allowed + ")");
}

std::string FormatWhat(const std::string& kind) {
  if (kind == "calibration") return "A vfsim calibration file, read by `vfsim calibrate`";
  if (kind == "fit") return "A fit, written by `vfsim calibrate` and read by a scenario's `calibration:`";
  if (kind == "paper_values") return "A paper's published values, read by the report and a calibration file's `paper_values:`";
  if (kind == "summary") return "A run's summary.json, written by every run";
  if (kind == "study") return "A user study of virtual-fixture laws, read by `vfsim study run`";
  return "A vfsim scenario file";
}

}  // namespace vfsim
