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
#include "tools/experiment/sweep_design.h"
#include "tools/experiment/sweep_folder.h"

namespace vfsim {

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

}  // namespace vfsim
