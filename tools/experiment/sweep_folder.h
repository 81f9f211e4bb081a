// A sweep's folder: one folder per point (a run: scenario.yaml, ticks.csv,
// summary.json), sweep.json (what the sweep is: its scenario, overrides,
// columns and every point's folder, in order; and which shard of it this
// folder holds) and sweep.csv, one line per point, built from the points'
// summaries. Written by a sweep, read back to resume, gathered by merge.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/experiment/output_dir.h"
#include "tools/experiment/summary.h"
#include "tools/experiment/sweep_design.h"

namespace vfsim {

// A line of sweep.csv: a point, as its summary.json says.
struct SweepRow {
  SweepPoint point;
  bool ran = false;  // false: no summary (not run)
  SummaryDigest summary;
};

// sweep.json of a sweep (its shard null), and the file written and read.
nlohmann::ordered_json SweepManifest(const SweepSpec& spec, const std::vector<std::string>& columns,
                                     const std::vector<SweepPoint>& points, const std::string& provenance);
void WriteSweepJson(const std::filesystem::path& path, const nlohmann::ordered_json& j);
// InputError naming the file if it is missing or not JSON.
nlohmann::ordered_json ReadSweepJson(const std::filesystem::path& path);
// The points of a sweep.json, in order, and its columns; InputError naming
// the file if it is not one vfsim wrote.
std::vector<SweepPoint> SweepPointsOf(const nlohmann::ordered_json& manifest, const std::filesystem::path& path,
                                      std::vector<std::string>* columns);
// The row of a point, from its folder's summary.json (not run if none).
SweepRow ReadSweepRow(const std::filesystem::path& dir, const SweepPoint& p);
// sweep.csv: the provenance line, then a line per row.
void WriteSweepCsv(const std::filesystem::path& path, const std::string& provenance,
                   const std::vector<std::string>& columns, const std::vector<SweepRow>& rows);
// The sweep's provenance line: vfsim and the checksums its points share.
std::string SweepProvenance(const std::vector<std::optional<Scenario>>& loaded);

// The points of a sweep folder's sweep.json, in order, and its value columns
// (InputError naming the file if it is missing or not one vfsim wrote).
std::vector<SweepPoint> ReadSweepPoints(const std::string& dir, std::vector<std::string>* columns);

// Gathers shard folders of one sweep (every shard exactly once) into out_dir:
// the points' folders copied, sweep.json and sweep.csv as one machine writes
// them. InputError if they are not the shards of one sweep, or if a point
// has no summary.json (a shard interrupted or lost), naming the points,
// unless allow_missing: then they are rows `not_run`.
std::vector<SweepRow> MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir,
                                  ExistingOutput existing, std::vector<std::string>* columns,
                                  bool allow_missing = false);

// Mean +- std of each point's runs over its seeds, to `out`.
void PrintSweepTable(const std::vector<std::string>& columns, const std::vector<SweepRow>& rows, std::ostream& out);

}  // namespace vfsim
