// Prediction bands conditioned on the None rows (approximate Bayesian
// computation by rejection): people drawn from the hand's documented human
// ranges (a Latin hypercube), each person's six table rows run, and the
// people whose four None cells agree with the paper's within a stated
// tolerance kept; the predicted cells' 5-95 % bands over the people kept.
// Declared in scenarios/paper/posterior.yaml (the draws, the tolerance and
// why, the ranges with no cited basis), run by `vfsim reproduce --posterior`
// (resumable and shardable like sweeps), its people written to
// results/posterior/people.csv, which REPORT.md reads.
#pragma once

#include <atomic>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "tools/experiment/sweep.h"
#include "tools/scenario/paper_values.h"

namespace vfsim {

struct PosteriorStudy {
  std::string path;
  int draws = 256;            // the people of the main study
  std::uint64_t seed = 1;     // the design's
  double tolerance = 2;       // kept: every None cell within this factor of the paper's
  std::string tolerance_basis;
  std::vector<std::string> uncited;  // human ranges with no cited basis
  int uncited_draws = 128;           // the people of each of the two variants below
  double widen = 1.5;                // the widened variant: each uncited range this many times as wide
};

// InputError naming file:line and key; the file must say `kind: posterior`.
PosteriorStudy ReadPosteriorStudy(const std::string& path);

// One person: their values, and the twelve cells (experiment/law/pos|ori).
struct Person {
  std::string variant;  // "documented", "uncited held", "uncited widened"
  int draw = 0;
  std::map<std::string, double> values;  // the design's keys
  std::map<std::string, double> cells;   // e.g. "translational/none/pos" (mm or deg); missing: the run faulted
  bool kept = false;
};

// The twelve cell names, "experiment/law/pos" and ".../ori", in table order.
std::vector<std::string> PosteriorCells();

// Kept: every None cell finite and within [paper / tolerance, paper x tolerance].
bool KeptBy(const Person& p, const PaperValues& paper, double tolerance);

// The hash people.csv records of what the study ran on: the study file, the
// fit and the paper's scenario files. A people.csv with another is stale.
std::string PosteriorInputsHash(const std::string& paper_dir);

// Runs the study into out_dir (out_dir/runs/<variant>/<row>/ as sweeps; with
// `resume`, points already completed are kept) and, unless `shard` leaves
// points of it to other shards, writes out_dir/people.csv. Returns the people
// (empty when sharded).
std::vector<Person> RunPosterior(const std::string& paper_dir, const PosteriorStudy& study, int jobs,
                                 const std::string& out_dir, bool resume, const Shard& shard, bool progress,
                                 const std::atomic<bool>* stop, std::ostream& log);

// people.csv, read back; `inputs` is the hash it was made from.
std::vector<Person> ReadPeople(const std::string& path, std::string* inputs, std::string* made_by);

// REPORT.md's section from people.csv (nothing if there is none); `fit_cells`
// (cell -> the fit's mean over the seeds, the tables') counts the predicted
// cells within 2x at the fit or inside their band.
void WritePosterior(std::ostream& md, const std::string& paper_dir, const PaperValues& paper,
                    const std::string& people_csv, const std::map<std::string, double>& fit_cells = {});

}  // namespace vfsim
