// The paper's experiment matrix, declared once, and running it: the k_d
// sweep (Sec. 5.1), the translational and pivot tables (Sec. 5.2) with the
// rows the findings compare them with, and Sec. 6's far target. `vfsim
// reproduce` runs it into results/ and tests/paper into a scratch folder, and
// both read the same PaperSim.
#pragma once

#include <atomic>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "sim/ring_monitor.h"
#include "tools/experiment/stats.h"
#include "tools/experiment/sweep.h"
#include "tools/paper/paper_findings.h"

namespace vfsim {

// One group of runs: a scenario file of scenarios/paper/ and its variant.
struct PaperGroup {
  std::string experiment;  // the PaperSim row's experiment, or "kd" / "far_target"
  std::string law;         // the variant: "none", "manual", ... ("" for the k_d sweep)
  std::string file;        // in scenarios/paper/
  std::string dir;         // its folder under the results, e.g. "translational/none"
  bool table = false;      // a row of Table I or II
  std::vector<std::string> sets = {};  // --set overrides of the file's variant
};
// Every group, in the order they run and are reported.
const std::vector<PaperGroup>& PaperMatrix();

// A reading of the paper's equations (scenarios/paper/README.md, "The
// paper's equations as written"): the scenarios as they stand, or read as a
// calibration file's `reading:` says and run with that file's fit.
struct PaperReading {
  std::string name;         // "as written", "ours"
  std::string calibration;  // in scenarios/paper/: its reading and (its output) its fit
  std::string dir;          // its runs under the results: "" for the scenarios' own, else e.g. "readings/ours"
};
// The scenarios' own reading first.
const std::vector<PaperReading>& PaperReadings();
// The --set overrides that run a reading: its calibration's `reading:` and
// `calibration.file` naming its fit (none for the scenarios' own).
std::vector<std::string> ReadingSets(const std::string& paper_dir, const PaperReading& reading);

// A row as REPORT.md shows it, over its seeds.
struct PaperRow {
  Stat pos, ori;
  int faults = 0;
  // The worst seed's share of ticks at which the twist limits, or a joint's
  // speed limit, held the command back; the largest hand force and torque.
  double twist_limited = 0, speed_limited = 0, hand_force_N = 0, hand_torque_Nm = 0;
  int ringing = 0;              // seeds whose loop rang
  double ring_angular_radps = 0, ring_linear_mps = 0;  // the largest high-frequency RMS over the seeds
  int chatter = 0;              // seeds with a window that chattered (RingRecord::chatter)
  ChatterRecord worst_chatter;  // the seed's worst window with the largest share
  long fixture_violations = 0;  // ticks past the fixture's bound, over the seeds
  int unfinished = 0;           // seeds whose hand did not finish its script (stalled, or the run too short)
};

struct PaperRuns {
  PaperSim sim;
  std::map<std::string, std::map<std::string, PaperRow>> rows;  // every group's, by experiment and law
  std::map<std::string, std::vector<SweepRun>> by_kd;          // the k_d sweep's runs by value
  int faults = 0;
};

// The seeds per row REPORT.md is written with (`vfsim reproduce`'s default and
// least), and so what tests/paper holds the findings to.
inline constexpr int kReportTrials = 5;

// Runs every group with `trials` seeds into out_dir/<group dir>/ (each
// folder replaced), `jobs` at a time, with a reading's overrides (ReadingSets).
PaperRuns RunPaperMatrix(const std::string& paper_dir, int trials, int jobs, const std::string& out_dir,
                         bool progress, const std::atomic<bool>* stop, std::ostream& log,
                         const std::vector<std::string>& reading_sets = {});

// The row of a group's runs.
PaperRow Summarise(const std::vector<SweepRun>& runs);

// A table group's runs over a design of people (the hand's values): one
// trial each, as long as the person's pace makes the whole motion, then the
// paper's hold at that pace (at most 4 times the paper's run).
SweepSpec PeopleSpec(const std::string& paper_dir, const PaperGroup& group, const Design& design);

// The q-quantile (0..1) of v, linearly interpolated.
double Quantile(std::vector<double> v, double q);

}  // namespace vfsim
