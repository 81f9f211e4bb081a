// A command's output folder (-o): refused when it holds something, replaced
// only when vfsim wrote it, resumed only by a sweep. Checked before anything
// is written.
#pragma once

#include <string>

namespace vfsim {

// What to do with an output folder that is not empty.
enum class ExistingOutput {
  kRefuse,  // bad input
  kResume,  // the same sweep: skip points that completed with the same resolved scenario
  kForce,   // a vfsim output folder: emptied first
};
// Checks out_dir before anything is written: creatable (InputError naming
// `flag` otherwise) and, if not empty, as `existing` says; then creates it.
// A folder is vfsim's when it holds summary.json, sweep.json, sweep.csv or
// fit.yaml (a run, a sweep, a calibration).
// `can_resume`: the command has --resume (a sweep's), and the refusal says so.
void PrepareOutputDir(const std::string& out_dir, const std::string& flag, ExistingOutput existing,
                      bool can_resume = true);

}  // namespace vfsim
