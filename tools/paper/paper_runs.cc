// The paper's runs: the matrix, each group as a sweep, and what the findings read.
#include "tools/scenario/paper_values.h"
#include "tools/paper/paper_runs.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <string>

#include "tools/experiment/calibration.h"
#include "tools/experiment/run_output.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/scenario_schema.h"

namespace vfsim {

namespace fs = std::filesystem;

const std::vector<PaperGroup>& PaperMatrix() {
  static const std::vector<PaperGroup> m = {
      {"kd", "", "kd_sweep.yaml", "kd_sweep", false},
      {"translational", "none", "translational.yaml", "translational/none", true},
      {"translational", "manual", "translational.yaml", "translational/manual", true},
      {"translational", "autonomous", "translational.yaml", "translational/autonomous", true},
      // Sec. 5's soft guidance against hard: what a finding compares the table with.
      {"translational", "none_hard", "translational.yaml", "translational/none_hard", false},
      {"pivot", "none", "pivot.yaml", "pivot/none", true},
      {"pivot", "manual", "pivot.yaml", "pivot/manual", true},
      {"pivot", "autonomous", "pivot.yaml", "pivot/autonomous", true},
      {"far_target", "manual", "far_target.yaml", "far_target/manual", false},
      {"far_target", "combined", "far_target.yaml", "far_target/combined", false},
      {"far_target", "autonomous", "far_target.yaml", "far_target/autonomous", false},
      // Sec. 6: the threshold combination from Sec. 5.1's start, above its
      // threshold (manual, then autonomous once below); and manual
      // compensation with a hand that lets go.
      {"handover", "", "kd_sweep.yaml", "handover", false, {"control.mode=combined"}},
      {"release", "", "release.yaml", "release", false},
  };
  return m;
}

const std::vector<PaperReading>& PaperReadings() {
  static const std::vector<PaperReading> r = {
      {"as written", "calibration.yaml", ""},
      {"ours", "calibration_ours.yaml", "readings/ours"},
  };
  return r;
}

std::vector<std::string> ReadingSets(const std::string& paper_dir, const PaperReading& reading) {
  if (reading.dir.empty()) return {};
  const Calibration c = LoadCalibration(paper_dir + "/" + reading.calibration);
  std::vector<std::string> sets;
  for (const CalibrationReading& g : c.reading) sets.push_back(g.key + "=" + g.value);
  if (c.output.empty()) throw InputError(c.file + ": a reading's calibration names its fit in `output`");
  sets.push_back("calibration.file=" + fs::path(c.output).filename().string());
  return sets;
}

PaperRow Summarise(const std::vector<SweepRun>& runs) {
  std::vector<double> pos, ori;
  PaperRow r;
  for (const SweepRun& run : runs) {
    if (!run.ran) {
      ++r.faults;  // counted as not completed
      continue;
    }
    const RunResult& res = run.outcome.result;
    pos.push_back(run.outcome.metrics.mean_pos_mm());
    ori.push_back(run.outcome.metrics.mean_ori_deg());
    r.faults += res.status != RunStatus::kCompleted;
    const double ticks = static_cast<double>(std::max(1L, res.ticks));
    r.twist_limited = std::max(r.twist_limited, res.safety.twist_limited.count / ticks);
    r.speed_limited = std::max(r.speed_limited, res.safety.speed_limited.count / ticks);
    r.hand_force_N = std::max(r.hand_force_N, run.outcome.metrics.max_hand_force_N);
    r.hand_torque_Nm = std::max(r.hand_torque_Nm, run.outcome.metrics.max_hand_torque_Nm);
    r.ringing += res.safety.ring.rings;
    r.ring_angular_radps = std::max(r.ring_angular_radps, res.safety.ring.hf_rms_angular_radps);
    r.ring_linear_mps = std::max(r.ring_linear_mps, res.safety.ring.hf_rms_linear_mps);
    if (const ChatterRecord& c = res.safety.ring.chatter; c.windows > 0) {
      ++r.chatter;
      if (r.worst_chatter.t_s < 0 || c.share() > r.worst_chatter.share()) r.worst_chatter = c;
    }
    r.fixture_violations += res.safety.fixture_violation.count;
    r.unfinished += !res.hand_script_finished();
  }
  r.pos = Of(pos);
  r.ori = Of(ori);
  return r;
}

namespace {

// A run's error series, every RowRuns::kSeriesEvery ticks, from its ticks.csv.
void AddSeries(const std::string& ticks_csv, RowRuns* row) {
  const std::map<std::string, std::vector<double>> t = ReadTicks(ticks_csv);
  std::vector<double> pos, ori;
  const std::vector<double>&p = t.at("err_pos_mm"), &o = t.at("err_ori_deg");
  for (std::size_t i = 0; i < p.size(); i += RowRuns::kSeriesEvery) pos.push_back(p[i]), ori.push_back(o[i]);
  row->pos_series.push_back(std::move(pos));
  row->ori_series.push_back(std::move(ori));
}

// When the combination's law turned from manual to autonomous (the mode
// column holds ActiveLaw's number).
HandOver HandOverOf(const std::map<std::string, std::vector<double>>& t) {
  const std::vector<double>&mode = t.at("mode"), &time_s = t.at("t");
  HandOver h;
  for (std::size_t i = 1; i < mode.size(); ++i)
    if (mode[i] == static_cast<double>(ActiveLaw::kAutonomous) &&
        mode[i - 1] == static_cast<double>(ActiveLaw::kManual)) {
      h.t_s = time_s[i];
      break;
    }
  return h;
}

// The error at the start, where the hand's wrench first vanishes (it let go),
// and at the end.
Release ReleaseOf(const std::map<std::string, std::vector<double>>& t, const std::vector<double>& err_mm) {
  Release r;
  r.start_mm = err_mm.front();
  r.at_release_mm = r.end_mm = err_mm.back();
  const char* hand[] = {"hand_fx", "hand_fy", "hand_fz", "hand_tx", "hand_ty", "hand_tz"};
  for (std::size_t i = 1; i < err_mm.size(); ++i) {
    bool gone = true;
    for (const char* c : hand) gone = gone && t.at(c)[i] == 0;
    if (gone) {
      r.at_release_mm = err_mm[i];
      break;
    }
  }
  return r;
}

}  // namespace

PaperRuns RunPaperMatrix(const std::string& paper_dir, int trials, int jobs, const std::string& out_dir,
                         bool progress, const std::atomic<bool>* stop, std::ostream& log,
                         const std::vector<std::string>& reading_sets) {
  PaperRuns runs;
  const PaperValues paper = ReadPaperValues(paper_dir + "/paper_values.yaml");
  // Each group's folder is the reproduction's own: replaced every time.
  SweepOptions options;
  options.jobs = jobs;
  options.existing = ExistingOutput::kForce;
  options.progress = options.tty = progress;
  options.stop = stop;
  for (const PaperGroup& g : PaperMatrix()) {
    SweepSpec spec;
    spec.file = paper_dir + "/" + g.file;
    spec.recorded_file = "scenarios/paper/" + g.file;
    spec.name = g.law;
    spec.sets = g.sets;
    spec.sets.insert(spec.sets.end(), reading_sets.begin(), reading_sets.end());
    spec.trials = trials;
    if (g.experiment == "kd") {
      std::string values;
      for (const std::string& v : paper.kd_values) values += (values.empty() ? "" : ",") + v;
      spec.varies = {ParseVary("control.k_d=" + values)};
      log << "k_d sweep (Sec. 5.1, Fig. 5)\n";
    } else {
      log << g.experiment << ", " << g.law << "\n";
    }
    const std::string dir = out_dir + "/" + g.dir;
    const SweepResult result = RunSweep(spec, options, dir);
    if (g.experiment == "kd") {
      PrintSweepTable(result.columns, result.rows, log);
      for (const SweepRun& r : result.runs) runs.by_kd[r.point.values[0]].push_back(r);
      for (const auto& [text, group] : runs.by_kd) {
        KdRun k;
        int n = 0;
        std::vector<double> halve;  // never: infinite
        for (const SweepRun& r : group) {
          if (!r.ran) continue;
          ++n;
          k.first_mm += r.outcome.metrics.first_pos_mm, k.last_mm += r.outcome.metrics.last_pos_mm;
          k.mean_pos_mm += r.outcome.metrics.mean_pos_mm(), k.mean_ori_deg += r.outcome.metrics.mean_ori_deg();
          halve.push_back(r.outcome.metrics.t_half_pos_s < 0 ? std::numeric_limits<double>::infinity()
                                                             : r.outcome.metrics.t_half_pos_s);
        }
        if (n == 0) continue;
        k.first_mm /= n, k.last_mm /= n, k.mean_pos_mm /= n, k.mean_ori_deg /= n;
        k.halve_s = Quantile(halve, 0.5);
        runs.sim.kd[std::stod(text)] = k;
      }
    } else if (g.experiment == "far_target") {
      double travel = 0;
      for (const SweepRun& r : result.runs)
        if (r.ran) travel = std::max(travel, r.outcome.metrics.max_travel_mm);
      runs.sim.far_travel_mm[g.law] = travel;
    } else if (g.experiment == "handover" || g.experiment == "release") {
      for (const SweepRun& r : result.runs) {
        if (!r.ran || !r.scenario.record_ticks) continue;
        const std::map<std::string, std::vector<double>> t = ReadTicks(dir + "/" + r.point.dir_name + "/ticks.csv");
        const std::vector<double>& e = t.at("err_pos_mm");
        if (e.empty()) continue;
        if (g.experiment == "handover") {
          HandOver h = HandOverOf(t);
          h.strokes_s = r.outcome.result.hand_script_length_s;
          runs.sim.handover.push_back(h);
        }
        else runs.sim.release.push_back(ReleaseOf(t, e));
      }
    } else {
      RowRuns& row = runs.sim.rows[g.experiment][g.law];
      for (const SweepRun& r : result.runs) {
        if (!r.ran) continue;
        row.pos_mm.push_back(r.outcome.metrics.mean_pos_mm());
        row.ori_deg.push_back(r.outcome.metrics.mean_ori_deg());
        if (r.scenario.record_ticks) AddSeries(dir + "/" + r.point.dir_name + "/ticks.csv", &row);
      }
    }
    runs.rows[g.experiment][g.law] = Summarise(result.runs);
    for (const SweepRun& r : result.runs) runs.faults += !r.ran || r.outcome.result.status != RunStatus::kCompleted;
  }
  return runs;
}

namespace {
constexpr double kLongest = 4;  // a study of people's runs: at most this many times the paper's, at the person's pace
}  // namespace

SweepSpec PeopleSpec(const std::string& paper_dir, const PaperGroup& g, const Design& design) {
  SweepSpec spec;
  spec.file = paper_dir + "/" + g.file;
  spec.recorded_file = "scenarios/paper/" + g.file;
  spec.name = g.law;
  spec.sets = {"record.ticks=false"};
  spec.design = design;
  spec.trials = 1;
  // Each person makes the whole motion, and the hold after it at their own
  // pace: the run ends hold / pace after their script has finished (a fixed
  // duration_s cut the slower third of the range off mid-script; duration_s
  // / pace still cut off the people whose grip could not push the tool at
  // their pace, who wait for it), and lasts at most kLongest times the
  // paper's run at their pace. A design without hand.pace runs at pace 1.
  const Scenario base = LoadScenario(spec.file, spec.name, spec.sets, {});
  if (!base.hand) throw std::logic_error(spec.file + ": a study of people needs a hand");
  const double duration_s = base.duration_s;
  const double hold_s = std::max(0.0, duration_s - ScriptDuration(base.hand->script));
  int pace_at = -1;
  for (std::size_t k = 0; k < design.bounds.size(); ++k)
    if (design.bounds[k].key == "hand.pace") pace_at = static_cast<int>(k);
  const std::size_t n_bounds = design.bounds.size();
  spec.derive = [duration_s, hold_s, pace_at, n_bounds](const SweepPoint& p) {
    // The design's values are the point's last ones, in the bounds' order.
    const double pace = pace_at < 0 ? 1.0 : std::stod(p.values[p.values.size() - n_bounds + static_cast<std::size_t>(pace_at)]);
    return std::vector<Override>{
        {"(a study of people)", "duration_s=" + ShortestDecimal(kLongest * duration_s / pace)},
        {"(a study of people)", "loop.stop_after_script_s=" + ShortestDecimal(hold_s / pace)}};
  };
  return spec;
}


double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(at);
  return i + 1 < v.size() ? v[i] + (at - static_cast<double>(i)) * (v[i + 1] - v[i]) : v.back();
}

}  // namespace vfsim
