// Output folders: refuse, resume or replace.
#include "tools/experiment/output_dir.h"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "tools/scenario/scenario_reader.h"

namespace vfsim {

namespace fs = std::filesystem;

void PrepareOutputDir(const std::string& out_dir, const std::string& flag, ExistingOutput existing, bool can_resume) {
  std::error_code ec;
  if (fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec))
    throw InputError(flag + " " + out_dir + ": not a folder (allowed: a new or empty folder)");
  if (fs::is_directory(out_dir, ec) && !fs::is_empty(out_dir, ec)) {
    bool ours = false;
    for (const char* mark : {"summary.json", "sweep.json", "sweep.csv", "fit.yaml"})
      ours = ours || fs::exists(fs::path(out_dir) / mark);
    if (existing == ExistingOutput::kRefuse)
      throw InputError(flag + " " + out_dir + ": not empty (allowed: a new or empty folder; " +
                       (can_resume ? "--resume to finish the sweep in it, " : "") + "--force to replace it)");
    if (!ours)
      throw InputError(flag + " " + out_dir + ": not empty and not a vfsim output folder: nothing replaced (allowed: "
                       "a new or empty folder, or one vfsim wrote)");
    if (existing == ExistingOutput::kForce)
      for (const fs::directory_entry& e : fs::directory_iterator(out_dir)) fs::remove_all(e.path());
  }
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir))
    throw InputError(flag + " " + out_dir + ": cannot create the folder: " + ec.message() +
                     " (allowed: a folder you can write)");
  const fs::path probe = fs::path(out_dir) / ".vfsim-write-test";
  if (!std::ofstream(probe)) throw InputError(flag + " " + out_dir + ": cannot write in it (allowed: a folder you can write)");
  fs::remove(probe, ec);
}

}  // namespace vfsim
