// summary.json: what a run ended with (status, fault, metrics, safety,
// provenance), written once by SummaryJson and read back by ParseSummary;
// the flags that keep a completed run from being a clean one; the run's
// summary line's note.
#pragma once

#include <string>
#include <vector>

#include "sim/closed_loop.h"
#include "tools/experiment/run_metrics.h"
#include "tools/scenario/scenario.h"

namespace vfsim {

// What a summary line must say beyond the status: "" for a clean run; for a
// fixture violation ", FIXTURE BOUND EXCEEDED (from t = .. s, .. ticks, peak
// .. mm / .. deg; bound .. mm / .. deg)"; for a loop that rang ", RINGING
// (.. mm/s, .. rad/s rms above .. Hz, near .. Hz, in .. of .. windows; limit
// .. mm/s, .. rad/s)".
std::string RunNote(const RunResult& result, const LoopConfig& loop);

// summary.json: deterministic for a scenario and seed (wall time is not in it).
std::string SummaryJson(const Scenario& s, const RobotModel& robot, const RunResult& result, const RunMetrics& metrics);
void WriteSummary(const std::string& path, const Scenario& s, const RobotModel& robot,
                  const RunResult& result, const RunMetrics& metrics);

// What keeps a completed run from being a clean one, declared once: each is a
// count of the run (ticks, windows, or 0/1) written to summary.json's "flags"
// and read back with it, so that the sweep's progress lines, its table and
// sweep.csv, `vfsim merge` and the Python DataFrame show every one.
struct RunFlag {
  const char* key;     // summary.json's "flags" key and sweep.csv's column
  const char* column;  // the sweep table's column: the runs flagged
  const char* words;   // the progress line's words
  long (*count)(const RunResult&);
};
const std::vector<RunFlag>& RunFlags();
// The run's counts, in RunFlags' order.
std::vector<long> FlagCounts(const RunResult& result);
// ", " joined words of the flags that are set ("" for none).
std::string FlagWords(const std::vector<long>& counts);

// What other commands read back from a summary.json (sweep.csv's columns,
// --resume, merge): summary.json's one reader, beside its one writer.
struct SummaryDigest {
  RunStatus status = RunStatus::kCompleted;
  std::vector<long> flags = std::vector<long>(RunFlags().size(), 0);  // RunFlags' order
  long flag(const std::string& key) const;  // by RunFlag::key; throws std::out_of_range for another
  // The code outside the scenario that ran: "plugin sha256 ..." or "python sha256 ..." / "python unhashed"; "" for
  // the scenario's own law of this vfsim.
  std::string code;
  std::string git_commit;  // provenance.git_commit: the build that ran it
  double mean_pos_mm = 0, max_pos_mm = 0, mean_ori_deg = 0, max_ori_deg = 0, t_half_pos_s = -1;
};
// InputError naming the file if it cannot be read or is not a summary vfsim
// wrote (a key missing, a status it does not know).
SummaryDigest ReadSummary(const std::string& path);
// The same from the text SummaryJson wrote; `name` is the file named in
// errors (file:line: key: ..., an unknown key refused as in a scenario).
SummaryDigest ParseSummary(const std::string& text, const std::string& name);

// summary.json's fields, for the documentation (`vfsim schema --kind
// summary`): the declaration ParseSummary reads through.
struct FieldDoc;
FieldDoc SummarySchema();

}  // namespace vfsim
