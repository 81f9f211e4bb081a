// A run's ticks: streamed to ticks.csv or ticks.npy as the run goes (one row
// per tick, base frame, SI units, the columns of tick_columns.h, documented in
// scenarios/README.md), and read back by column.
#pragma once

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/closed_loop.h"
#include "tools/experiment/run_metrics.h"
#include "tools/experiment/tick_columns.h"

namespace vfsim {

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
  class Writer;  // the thread, its queue and the formatting (tick_log.cc)
  std::string path_;
  TickLayout layout_;
  RunMetrics metrics_;
  std::unique_ptr<Writer> writer_;  // null without a path, and after Close
};

}  // namespace vfsim
