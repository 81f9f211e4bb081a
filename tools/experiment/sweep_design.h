// A sweep's design: the product of varied values (--vary) crossed with a
// random design (--sample, Latin hypercube or uniform), several seeds each,
// expanded into its points in order, and a shard's share of them.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tools/scenario/scenario.h"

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

}  // namespace vfsim
