// User studies of virtual-fixture laws (vfsim study): a study file's tasks,
// conditions, trials, order and participants; the plan it expands into (one
// trial per participant, condition, task and repetition, in each
// participant's order); running the plan's trials with simulated participants
// (the scripted hand, its documented human ranges drawn per participant),
// resumed where it stopped; and the tidy table of trials the analysis reads
// (tools/study_analyze.py).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "tools/scenario/schema.h"

namespace vfsim {

enum class StudyOrder { kLatinSquare, kRandom, kFixed };
VFSIM_ENUM_NAMES(StudyOrder, kStudyOrderNames,
    {StudyOrder::kLatinSquare, "latin_square"}, {StudyOrder::kRandom, "random"}, {StudyOrder::kFixed, "fixed"})

struct StudyFile {
  std::string path, name;
  struct Task {
    std::string name, file, variant;  // file: as resolved (beside the study file)
    std::vector<std::string> sets;    // "key=value" for every trial of this task (record.ticks=false, ...)
  };
  std::vector<Task> tasks;
  struct Condition {
    std::string name;
    std::vector<std::string> sets;  // "key=value", as --set takes them
  };
  std::vector<Condition> conditions;
  int trials = 3;    // per participant, condition and task
  int practice = 0;  // per participant and condition, before its trials (not analysed)
  StudyOrder order = StudyOrder::kLatinSquare;
  std::uint64_t seed = 1;
  std::vector<std::string> metrics;  // summary.json's dotted keys (metrics.err_pos_mm.mean, ...)
  std::vector<std::string> ids;      // real participants' pseudonyms; empty: simulated
  int simulated = 0;                 // simulated participants drawn from the hand's human ranges
};

// Reads and checks a study file: every key (file:line), every task x
// condition loaded as a scenario once (its refusal named at the condition's
// line), every metric a number of summary.json. InputError on bad input.
StudyFile ReadStudy(const std::string& path);
FieldDoc StudySchema();

// One trial of the plan, and where its run folder lies (under the study's).
struct StudyTrial {
  std::string participant, condition, task;
  int trial = 0;         // 1, 2, ... within (participant, condition, task); practice: -1, -2, ...
  bool practice = false;
  int block = 0;         // the condition's place in this participant's order, 1 ..
  int position = 0;      // the trial's place in this participant's sequence, 1 ..
  std::uint64_t seed = 0;
  std::vector<std::string> sets;  // the participant's draws, the condition's sets, the seed
  std::string folder;             // participant/condition/task_trial (practice: task_practice1, ...)
};

// A participant's order of the conditions: the balanced Latin square's row
// (Williams: each condition follows each other once; an odd count takes the
// square and its mirror, 2n rows), a shuffle from the study's seed, or the
// file's order.
std::vector<int> ConditionOrder(StudyOrder order, int conditions, int participant, std::uint64_t seed);

// The simulated participants' ids (S01, S02, ...) and their hands: each
// documented human range of the scenario schema drawn once per participant,
// a Latin hypercube over the study's participants (the study's seed).
std::vector<std::string> SimulatedIds(int n);
std::vector<std::vector<std::string>> SimulatedHands(int n, std::uint64_t seed);

std::vector<StudyTrial> PlanStudy(const StudyFile& study);

struct StudyRunOptions {
  int jobs = 1;
  bool redo_faulted = false;  // a trial that faulted runs again (otherwise it is kept, as recorded)
  bool progress = true;
  const std::atomic<bool>* stop = nullptr;
};
struct StudyRunReport {
  int total = 0, ran = 0, kept = 0, faulted = 0;
  bool interrupted = false;
};
// The study's folder made ready: study.json written, or checked to be this
// study's plan (InputError otherwise); returns the plan.
std::vector<StudyTrial> PrepareStudy(const StudyFile& study, const std::string& dir);
// Whether a trial's folder holds it finished by this build: a summary that
// says completed (or faulted, unless redo_faulted) and names this build's
// commit (a trial of other code is run again: a cache is reused only when it
// is its own), and, with `resolved` not empty, beside that resolved scenario.
// `faulted` says which.
bool TrialDone(const std::string& folder, const std::string& resolved, bool redo_faulted, bool* faulted);

// Runs the plan into dir: study.json (the plan; a folder holding another
// study's plan is refused), then each trial's run folder. A trial whose
// summary says completed (or faulted, unless redo_faulted) beside the same
// resolved scenario is kept: an interrupted study resumes where it stopped,
// losing at most the trials in progress, which are removed.
StudyRunReport RunStudy(const StudyFile& study, const StudyRunOptions& options, const std::string& dir);

// The tidy table of a study folder's trials (trials.csv: participant,
// condition, task, trial, block, position, practice, status, then each
// metric), from study.json and the trials' summaries. Returns its text;
// a trial not yet run is left out.
std::string StudyTable(const std::string& dir);

}  // namespace vfsim

namespace vfsim {

// vfsim study analyze DIR: trials.csv from the folder, then the analysis
// (tools/study_analyze.py under Debian's /usr/bin/python3: statsmodels,
// scipy) into analysis.json and analysis.md, then a plot per task and metric
// (study_<task>_<metric>.png: each participant's mean per condition, and the
// conditions' means with their 95 % intervals). Returns the analysis's exit
// status; InputError for a folder that is no study's.
int AnalyzeStudy(const std::string& dir, double alpha, bool plots);

// vfsim study power: the simulated study run `repeats` times at each number
// of participants (fresh participants each time: the seed moves), each
// analysed; for each pair of conditions and each metric, the share of
// repeats whose Holm-corrected paired test finds a difference at alpha.
// Writes power.csv, power.md and power_<task>_<metric>.png into dir.
void StudyPower(const StudyFile& study, const std::vector<int>& sizes, int repeats, double alpha,
                const StudyRunOptions& options, const std::string& dir);

}  // namespace vfsim
