// Sweeps: the product of varied values and a random design, several seeds
// each, run in parallel on one machine or as disjoint shards on many, resumed
// after an interruption, and merged into what one machine would have written.
//
// A sweep's folder holds one folder per point (a run: scenario.yaml,
// ticks.csv, summary.json), sweep.json (what the sweep is: its scenario,
// overrides, columns and every point's folder, in order; and which shard of
// it this folder holds) and sweep.csv, one line per point this folder holds,
// built from the points' summaries.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "tools/experiment/experiment.h"
#include "tools/experiment/output_dir.h"

namespace vfsim {

// --vary key=SPEC: "v1,v2,..." (commas inside [ ] or { } belong to a value),
// a range "first:step:last" (last included when the steps reach it), or
// "linspace(first,last,n)". Range values are written with 12 significant
// digits (0:0.1:0.3 gives 0, 0.1, 0.2, 0.3). `seed=` values are the trial
// seeds themselves (non-negative integers).
struct Vary {
  std::string key;
  std::vector<std::string> values;
};
Vary ParseVary(const std::string& text);

// --bounds key=low:high, a dimension of a random design.
struct Bound {
  std::string key;
  double low = 0, high = 0;
};
Bound ParseBound(const std::string& text);

// --sample N --design lhs|uniform --bounds ... --design-seed S: N points in
// the box of the bounds, Latin-hypercube (each dimension's N strata used once)
// or independent uniform, from a 64-bit Mersenne twister seeded with S (the
// same points on every machine). Crossed with the --vary grid.
struct Design {
  int samples = 0;  // 0: no random design
  std::string kind = "lhs";
  std::vector<Bound> bounds;
  std::uint64_t seed = 1;
};
// samples x bounds values, as the scenario will read them.
std::vector<std::vector<std::string>> SampleDesign(const Design& d);

struct SweepPoint;

struct SweepSpec {
  // sweep.json's name for the scenario file; empty: `file` as given. A
  // program that runs a file of its own (the reproduction) names it relative
  // to the repository, so that no path of the machine is written.
  std::string recorded_file;
  std::string file, name;         // the scenario, and which of a file's
  std::vector<std::string> sets;  // --set, for every point
  std::vector<Vary> varies;
  Design design;
  int trials = 1;  // seeds per point: seed, seed+1, ... (1 with --vary seed)
  // For programs (the reproduction's studies of people): overrides a point's
  // values imply, appended to its own (e.g. a run as long as its pace makes
  // its script). Not a command-line feature; sweep.json records the points'
  // values, and the resolved scenarios record what it set.
  std::function<std::vector<Override>(const SweepPoint&)> derive;
};

// One run of a sweep: its overrides and the name of its folder.
struct SweepPoint {
  std::vector<Override> overrides;  // the values and the seed, over the user's --set
  std::vector<std::string> values;  // one per column (SweepColumns)
  std::uint64_t seed = 0;
  std::string dir_name;
};

// sweep.csv's value columns: the varied keys (not `seed`, which has its own
// column), then the design's.
std::vector<std::string> SweepColumns(const SweepSpec& spec);
// Every run, in order: the grid (first --vary slowest), each grid point
// crossed with each sample, each with its seeds. Checks the spec (InputError).
std::vector<SweepPoint> ExpandSweep(const SweepSpec& spec, std::uint64_t base_seed);

// --shard K/N: this machine runs points K, K+N, K+2N, ... (0 <= K < N).
struct Shard {
  int index = 0, count = 1;
};
Shard ParseShard(const std::string& text);

struct SweepOptions {
  int jobs = 1;
  Shard shard;
  ExistingOutput existing = ExistingOutput::kRefuse;
  // Progress on stderr: on a terminal one line kept current; otherwise a
  // line per finished run and, every `progress_every_s` and at the end, one
  // with done/total, elapsed, ETA.
  bool progress = true, tty = false;
  double progress_every_s = 30;
  const std::atomic<bool>* stop = nullptr;
  const CodeLaw* law = nullptr;  // in place of the scenario's (Python's vfsim.sweep(law=...)); null: its own
};

// A line of sweep.csv: a point, as its summary.json says.
struct SweepRow {
  SweepPoint point;
  bool ran = false;  // false: no summary (not run)
  SummaryDigest summary;
};

struct SweepRun {
  SweepPoint point;
  Scenario scenario;
  RunOutcome outcome;
  bool ran = false;      // false: stopped before this point ran, or resumed
  bool resumed = false;  // its completed summary was kept
};

struct SweepResult {
  std::vector<std::string> columns;
  std::vector<SweepRun> runs;  // this shard's points
  std::vector<SweepRow> rows;  // sweep.csv's lines
};

// Loads and checks every point first (bad input: InputError, nothing
// written), checks the folder, then runs this shard's points on `jobs`
// threads into out_dir/<point>/ and writes sweep.json and sweep.csv.
SweepResult RunSweep(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir);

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
