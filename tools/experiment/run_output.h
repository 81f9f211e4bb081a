// What a run writes: ticks.csv streamed as the run goes (one row per tick,
// base frame, SI units, columns documented in scenarios/README.md), the
// metrics of Tables I-II accumulated on the way, and summary.json at the end.
#pragma once

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/closed_loop.h"
#include "tools/experiment/tick_columns.h"
#include "tools/scenario/scenario.h"

namespace vfsim {

// Eq. (19) over a run, as in Tables I-II.
struct RunMetrics {
  long ticks = 0;
  double sum_pos_mm = 0, max_pos_mm = 0;
  double sum_ori_deg = 0, max_ori_deg = 0;
  // For the k_d sweep (Fig. 5): the first and last position error, and when
  // it first fell to half the first (-1: never).
  double first_pos_mm = 0, last_pos_mm = 0, t_half_pos_s = -1;
  // The largest force and torque the hand put on the handle at a tick.
  double max_hand_force_N = 0, max_hand_torque_Nm = 0;
  // The farthest the TCP got from where it was at the first tick.
  double max_travel_mm = 0;
  Vec3 first_tcp_B = Vec3::Zero();
  // Against the true target (a moving one, measured by a navigation system).
  double sum_true_pos_mm = 0, max_true_pos_mm = 0, sum_true_ori_deg = 0, max_true_ori_deg = 0;
  double mean_pos_mm() const { return ticks ? sum_pos_mm / ticks : 0; }
  double mean_ori_deg() const { return ticks ? sum_ori_deg / ticks : 0; }
  void Add(const TickRecord& r);
};


// A ticks.csv or ticks.npy (with its ticks.npy.json) by column; `mode` as its
// ActiveLaw number (0 none, 1 manual, 2 autonomous), any other text in a CSV as
// NaN. Throws std::runtime_error naming the file if it cannot be read.
std::map<std::string, std::vector<double>> ReadTicks(const std::string& path);

// The ticks file a scenario records, by record.format: "ticks.csv" or "ticks.npy".
std::string TicksFileName(const std::string& record_format);
// A run folder's ticks file, whichever format it was recorded in; "" if none.
std::string FindTicks(const std::string& run_dir);

// The .npy format (NumPy's format.rst, version 1.0) of float64 rows: its
// header for `rows` rows of `columns`, padded to kNpyHeaderBytes so that it can
// be rewritten in place once the number of rows is known.
inline constexpr std::size_t kNpyHeaderBytes = 128;
std::string NpyHeader(long rows, int columns);

// A TickSink that streams the ticks (if path is not empty) and keeps metrics:
// ticks.csv, or with a path ending in .npy, ticks.npy and ticks.npy.json.
// The rows are formatted and written on a thread of the log's own, in blocks,
// so that the loop producing them waits neither for the number formatting
// (ticks.csv's shortest round-trip digits: 5 % of a run's instructions) nor for the disk;
// Close and the destructor write every row handed over before they return.
class TickLog : public TickSink {
 public:
  // `joints`: the arm's joint names, for the per-joint columns.
  explicit TickLog(const std::string& path, const std::vector<std::string>& joints = RobotNames{}.joints);
  ~TickLog() override;
  TickLog(const TickLog&) = delete;
  TickLog& operator=(const TickLog&) = delete;

  void OnTick(const TickRecord& r) override;
  const RunMetrics& metrics() const { return metrics_; }
  // Writes the rows still queued, flushes and closes; OutputError naming the
  // file if any of it could not be written (a full disk, a file-size limit).
  // The destructor writes the queued rows and closes, reporting nothing.
  void Close();

  // Rows per block handed to the writing thread.
  static constexpr int kBlockRows = 256;

 private:
  class Writer;  // the thread, its queue and the formatting (run_output.cc)
  std::string path_;
  TickLayout layout_;
  RunMetrics metrics_;
  std::unique_ptr<Writer> writer_;  // null without a path, and after Close
};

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
  double mean_pos_mm = 0, max_pos_mm = 0, mean_ori_deg = 0, max_ori_deg = 0, t_half_pos_s = -1;
};
// InputError naming the file if it cannot be read or is not a summary vfsim
// wrote (a key missing, a status it does not know).
SummaryDigest ReadSummary(const std::string& path);
// The same from the text SummaryJson wrote; `name` is the file named in errors.
SummaryDigest ParseSummary(const std::string& text, const std::string& name);

}  // namespace vfsim
