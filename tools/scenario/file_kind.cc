// File kinds, and the refusal that names the right command.
#include "tools/scenario/file_kind.h"

#include "tools/scenario/scenario_reader.h"

namespace vfsim {

namespace {

constexpr FileKind kKinds[] = {FileKind::kScenario, FileKind::kCalibration, FileKind::kFit, FileKind::kPaperValues,
                               FileKind::kLedger, FileKind::kPosterior, FileKind::kStudy};

// What reads a file of this kind.
const char* ReadBy(FileKind kind) {
  switch (kind) {
    case FileKind::kScenario: return "`vfsim run` (and sweep, render, reproduce)";
    case FileKind::kCalibration: return "`vfsim calibrate`";
    case FileKind::kFit: return "a scenario's `calibration: {file, experiment}`";
    case FileKind::kPaperValues: return "a calibration file's `paper_values:`";
    case FileKind::kLedger: return "`vfsim reproduce` (REPORT.md's ledger)";
    case FileKind::kPosterior: return "`vfsim reproduce --posterior`";
    case FileKind::kStudy: return "`vfsim study run` (and power)";
  }
  return "?";
}

}  // namespace

const char* ToString(FileKind kind) {
  switch (kind) {
    case FileKind::kScenario: return "scenario";
    case FileKind::kCalibration: return "calibration";
    case FileKind::kFit: return "fit";
    case FileKind::kPaperValues: return "paper_values";
    case FileKind::kLedger: return "ledger";
    case FileKind::kPosterior: return "posterior";
    case FileKind::kStudy: return "study";
  }
  return "?";
}

void RequireKind(const YAML::Node& root, const std::string& file, FileKind expected) {
  const YAML::Node k = root.IsMap() ? root["kind"] : YAML::Node();
  const int line = k.IsDefined() ? k.Mark().line + 1 : 1;
  const std::string where = file + ":" + std::to_string(line) + ": kind: ";
  std::string allowed;
  for (FileKind kind : kKinds) allowed += (allowed.empty() ? "" : ", ") + std::string(ToString(kind));
  if (!k.IsDefined()) {
    if (expected == FileKind::kScenario) return;
    throw InputError(where + "missing: a file without `kind:` is a scenario, read by " + ReadBy(FileKind::kScenario) +
                     ", not by " + ReadBy(expected) + " (allowed: a " + ToString(expected) + " file, with kind: " +
                     ToString(expected) + ")");
  }
  const std::string text = k.IsScalar() ? k.as<std::string>() : "a map or list";
  for (FileKind kind : kKinds) {
    if (text != ToString(kind)) continue;
    if (kind == expected) return;
    throw InputError(where + text + ": this is a " + text + " file, read by " + ReadBy(kind) + ", not by " +
                     ReadBy(expected) + " (allowed: a " + ToString(expected) + " file)");
  }
  throw InputError(where + text + ": not a kind of vfsim file (allowed: " + allowed + ")");
}

OwnFile::OwnFile(const std::string& path, const char* what, FileKind kind)
    : root(ReadYamlFile(path, what)),
      layer((RequireKind(root, path, kind), Layer{root, path})),
      read(YAML::NodeType::Map),
      reader({layer}, "", read) {
  reader.Skip("kind");
}

}  // namespace vfsim
