// Every checkable claim the paper makes about its results (Sec. 5-6): each
// sentence that states a number, a ratio, an ordering, a shape ("continuously
// increased", "the same pattern") or a comparison ("similar", "considerably")
// is a finding, with the sentence quoted, the measure that tests it and the
// band in which it holds. Defined once: REPORT.md lists every one as held or
// not, and tests/paper asserts every one (tests/paper/paper_regression_test.cc).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tools/scenario/paper_values.h"

namespace vfsim {

// One row of a table (an experiment run with one law), over its seeds.
struct RowRuns {
  std::vector<double> pos_mm, ori_deg;  // each seed's mean error (Eq. 19)
  // Each seed's error over the run, sampled every kSeriesEvery ticks (10 Hz).
  std::vector<std::vector<double>> pos_series, ori_series;
  static constexpr int kSeriesEvery = 20;
  double pos() const;  // means over the seeds
  double ori() const;
};

// The k_d sweep (Fig. 5) at one k_d: means over the seeds.
struct KdRun {
  double first_mm = 0, last_mm = 0;  // the position error at the first and the last tick
  double mean_pos_mm = 0, mean_ori_deg = 0;
  // The median over the seeds of the time until the position error first
  // falls to half its start (s); +inf where most seeds never get there.
  double halve_s = 0;
};

// One run of a single-row experiment, per seed.
struct HandOver {  // Sec. 6's combination from above its threshold
  double t_s = -1;  // when autonomous compensation took over from manual (-1: never)
  double strokes_s = 0;  // how long that run's hand script (its strokes) lasted
};
struct Release {  // manual compensation, the hand letting go
  double start_mm = 0, at_release_mm = 0, end_mm = 0;  // the position error
};

// What the simulation gave.
struct PaperSim {
  // "translational", "pivot" -> "none", "manual", "autonomous", and the rows
  // some findings need beside them ("combined", "none_hard").
  std::map<std::string, std::map<std::string, RowRuns>> rows;
  std::map<double, KdRun> kd;  // k_d -> its runs
  // Sec. 6's far target, nobody pushing: "manual", "combined", "autonomous"
  // -> the farthest the TCP got from where it started (mm), over the seeds.
  std::map<std::string, double> far_travel_mm;
  std::vector<HandOver> handover;  // from Sec. 5.1's start under the threshold combination
  std::vector<Release> release;    // Sec. 5.1's start, one stroke, then the hand lets go
};

struct Finding {
  std::string id;       // e.g. pivot.none_manual_same_pattern
  std::string section;  // where the paper says it, e.g. "5.2.2, Fig. 10"
  std::string quote;    // the paper's sentence (or the part of it tested)
  std::string measure;  // what `value` is, in words
  double value = 0;     // the simulation's measure
  double lo = 0, hi = 0;  // it holds within [lo, hi]
  std::string paper;    // the paper's own measure where its numbers give one, else its words
  bool holds = false;
  // Holds by how the law or the set-up is written, whatever the simulation
  // does (why, in words; "" for a finding that is evidence). Counted apart.
  std::string by_construction;
};

// The ids of every finding, in the paper's order (whatever the simulation gave).
std::vector<std::string> PaperFindingIds();

// Every finding whose inputs `sim` has, in the paper's order; `paper` is
// scenarios/paper/paper_values.yaml.
std::vector<Finding> PaperFindings(const PaperSim& sim, const PaperValues& paper);

// Pearson's correlation of two series over their common length (0 if either
// is constant), and Spearman's rank correlation of a series against time.
double Correlation(const std::vector<double>& a, const std::vector<double>& b);
double TrendCorrelation(const std::vector<double>& a);
// Spearman's rank correlation of two series of one length.
double RankCorrelation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace vfsim
