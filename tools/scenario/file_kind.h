// The kinds of YAML file vfsim reads, each told by its top-level `kind:`
// (a scenario may leave it out): scenarios, calibration files (vfsim
// calibrate), the fits they write (read by scenarios' `calibration:`) and a
// paper's published values (read by calibration files' `paper_values:` and
// the report), and the ledger of what the paper's scenarios rest on, the study of its
// prediction bands, and user studies (vfsim study). A command handed another command's file says which command
// reads it, instead of refusing its keys one by one.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "tools/scenario/scenario_reader.h"

namespace vfsim {

enum class FileKind { kScenario, kCalibration, kFit, kPaperValues, kLedger, kPosterior, kStudy };
const char* ToString(FileKind kind);  // as `kind:` writes it

// Refuses (InputError naming the file, the line, the kind and what reads it)
// a file whose `kind:` is not `expected`, or is not a kind at all. A file
// without `kind:` is a scenario.
void RequireKind(const YAML::Node& root, const std::string& file, FileKind expected);

// One of vfsim's own files (a fit, the paper's values) opened for a strict
// read: ReadYamlFile (`what` names it in messages), its `kind:` required and
// accepted, and `reader` over it, whose Finish refuses any key left unread.
struct OwnFile {
  OwnFile(const std::string& path, const char* what, FileKind kind);
  OwnFile(const OwnFile&) = delete;
  OwnFile& operator=(const OwnFile&) = delete;
  YAML::Node root;
  Layer layer;          // for Where(layer, node) in messages
  YAML::Node read;      // what reader records (unused by these files)
  ScenarioReader reader;
};

}  // namespace vfsim
