// Reproducing the paper: the runs, the tables, REPORT.md.
#include "tools/paper/paper_report.h"

#include "tools/paper/paper_figures.h"
#include "tools/paper/paper_findings.h"
#include "tools/experiment/stats.h"
#include "tools/experiment/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace vfsim {

namespace fs = std::filesystem;

std::string PaperValuesPath() { return VFSIM_SOURCE_DIR "/scenarios/paper/paper_values.yaml"; }

namespace {

struct Row {  // one control law of a table, over its seeds
  Stat pos, ori;
  int faults = 0;
  // The worst seed's share of ticks the twist limits, or a joint's speed
  // limit, held the command back; the largest hand force and torque.
  double twist_limited = 0, speed_limited = 0, hand_force_N = 0, hand_torque_Nm = 0;
};

Row Summarise(const std::vector<SweepRun>& runs) {
  std::vector<double> pos, ori;
  Row r;
  for (const SweepRun& run : runs) {
    if (!run.ran) {
      ++r.faults;  // counted as not completed
      continue;
    }
    pos.push_back(run.outcome.metrics.mean_pos_mm());
    ori.push_back(run.outcome.metrics.mean_ori_deg());
    r.faults += run.outcome.result.status != RunStatus::kCompleted;
    const double ticks = std::max(1L, run.outcome.result.ticks);
    r.twist_limited = std::max(r.twist_limited, run.outcome.result.safety.twist_limited_ticks / ticks);
    r.speed_limited = std::max(r.speed_limited, run.outcome.result.safety.speed_limited_ticks / ticks);
    r.hand_force_N = std::max(r.hand_force_N, run.outcome.metrics.max_hand_force_N);
    r.hand_torque_Nm = std::max(r.hand_torque_Nm, run.outcome.metrics.max_hand_torque_Nm);
  }
  r.pos = Of(pos);
  r.ori = Of(ori);
  return r;
}

const char* kLaws[] = {"none", "manual", "autonomous"};

bool Within2x(double sim, double paper) { return sim >= paper / 2 && sim <= paper * 2; }

// The table; counts the predicted cells (manual, autonomous) within 2x.
void WriteTable(std::ostream& md, const char* title, const YAML::Node& paper, const std::map<std::string, Row>& sim,
                int* predicted_within, int* predicted) {
  md << "### " << title << "\n\n"
     << "| Control | pos. paper (mm) | pos. sim (mm) | sim/paper | ori. paper (deg) | ori. sim (deg) | sim/paper | "
        "twist-limited ticks | joint-speed-limited ticks | peak hand force / torque |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const char* law : kLaws) {
    const double pp = paper[law]["pos_mm"].as<double>(), po = paper[law]["ori_deg"].as<double>();
    const Row& r = sim.at(law);
    const bool fitted = std::string(law) == "none";
    const auto mark = [&](double s, double p) {
      if (fitted) return std::string(" (fit)");
      ++*predicted;
      const bool in = Within2x(s, p);
      *predicted_within += in;
      return std::string(in ? " ✓" : " ✗");
    };
    md << "| " << law << " | " << Fmt("%.4f", pp) << " | " << PlusMinus(r.pos, "%.4f") << " | "
       << Fmt("%.2f", r.pos.mean / pp) << mark(r.pos.mean, pp) << " | " << Fmt("%.4f", po) << " | "
       << PlusMinus(r.ori, "%.4f") << " | " << Fmt("%.2f", r.ori.mean / po) << mark(r.ori.mean, po) << " | "
       << Fmt("%.1f %%", 100 * r.twist_limited) << " | " << Fmt("%.1f %%", 100 * r.speed_limited) << " | "
       << Fmt("%.1f N", r.hand_force_N) << " / " << Fmt("%.2f N·m", r.hand_torque_Nm) << " |\n";
  }
  md << "\n";
}

// The paper's findings as ratios to the uncompensated row, paper beside sim.
void WriteRatios(std::ostream& md, const YAML::Node& paper, const std::map<std::string, Row>& sim) {
  md << "| ratio to none | paper | sim |\n|---|---|---|\n";
  for (const char* law : {"manual", "autonomous"})
    for (const char* q : {"pos", "ori"}) {
      const std::string key = std::string(q) + (q[0] == 'p' ? "_mm" : "_deg");
      const double p = paper[law][key].as<double>() / paper["none"][key].as<double>();
      const Stat& a = q[0] == 'p' ? sim.at(law).pos : sim.at(law).ori;
      const Stat& b = q[0] == 'p' ? sim.at("none").pos : sim.at("none").ori;
      md << "| " << law << ", " << (q[0] == 'p' ? "position" : "orientation") << " | " << Fmt("%.3f", p)
         << " | " << Fmt("%.3f", a.mean / b.mean) << " |\n";
    }
  md << "\n";
}

}  // namespace

namespace {

// The figures of `prefix` (e.g. "figures/fig6"), as Markdown images.
std::string Images(const FigureFiles& f, const std::vector<std::string>& prefixes) {
  std::string md;
  for (const std::string& prefix : prefixes)
    for (const auto& [caption, file] : f.figures)
      if (file.rfind(prefix, 0) == 0) md += "![" + caption + "](" + file + ")\n\n*" + caption + "*\n\n";
  return md;
}

}  // namespace

namespace {

// The committed fit and the cross-checks: their values and residuals.
void WriteFitFile(std::ostream& md, const std::string& path) {
  const YAML::Node fit = YAML::LoadFile(path);
  md << "`" << fs::path(path).filename().string() << "`, written by `" << fit["command"].as<std::string>()
     << "` (" << fit["evaluations"].as<int>() << " evaluations, objective " << Fmt("%.4f", fit["objective"].as<double>())
     << ").\n\n";
  md << "| value | where | fitted |\n|---|---|---|\n";
  const auto rows = [&](const YAML::Node& values, const std::string& where) {
    for (const auto& [key, node] : LeafNodes(values))
      md << "| `" << key << "` | " << where << " | " << Fmt("%.4g", node.as<double>()) << " |\n";
  };
  rows(fit["shared"], "every experiment");
  for (auto it = fit["experiments"].begin(); it != fit["experiments"].end(); ++it)
    rows(it->second, it->first.as<std::string>());
  md << "\n";
  md << "| row | metric | paper | sim | sim/paper | fitted or predicted |\n|---|---|---|---|---|---|\n";
  for (const char* list : {"residuals", "checks"})
    for (const YAML::Node& r : fit[list])
      md << "| " << r["experiment"].as<std::string>() << " " << r["name"].as<std::string>() << " | "
         << r["metric"].as<std::string>() << " | " << Fmt("%.4f", r["target"].as<double>()) << " | "
         << Fmt("%.4f", r["sim"].as<double>()) << " | " << Fmt("%.2f", r["ratio"].as<double>()) << " | "
         << (std::string(list) == "residuals" ? "fitted" : "predicted") << " |\n";
  md << "\n";
}

}  // namespace

void WriteCalibration(std::ostream& md, const std::string& paper_dir) {
  md << "## Calibration\n\n"
     << "Fitted on the None rows only (`scenarios/paper/calibration.yaml`, protocol `paper`, enforced by "
        "`vfsim calibrate`): robot and servo values shared by both experiments, the hand's bias per experiment "
        "within its human range, no controller setting. The paper's scenarios read the result, ";
  WriteFitFile(md, paper_dir + "/fitted.yaml");
  for (const char* cross : {"crosscheck_table1.fit.yaml", "crosscheck_table2.fit.yaml"}) {
    const std::string path = paper_dir + "/" + cross;
    if (!fs::exists(path)) continue;
    md << "**Cross-check**: the same knobs, the hand's bias shared, fitted on one table's None row and used to "
          "predict the other's: ";
    WriteFitFile(md, path);
  }
}

namespace {

// Every run of the reproduction, by experiment.
struct PaperRuns {
  std::vector<SweepRun> kd;                                   // Fig. 5
  std::map<std::string, std::map<std::string, Row>> tables;  // experiment -> law -> row
  std::map<std::string, std::vector<SweepRun>> by_kd;         // the k_d sweep's runs by value
  int faults = 0;
  double far_travel_mm = 0;  // Sec. 6: the farthest the TCP went towards a far target
};

int Faults(const std::vector<SweepRun>& runs) {
  int n = 0;
  for (const SweepRun& r : runs) n += !r.ran || r.outcome.result.status != RunStatus::kCompleted;
  return n;
}

PaperRuns RunPaperExperiments(const std::string& paper_dir, const YAML::Node& paper, const std::string& out_dir,
                              int trials, int jobs, bool progress, const std::atomic<bool>* stop, std::ostream& log) {
  PaperRuns runs;
  // Each experiment's folder is the reproduction's own: replaced every time.
  SweepOptions options;
  options.jobs = jobs;
  options.existing = ExistingOutput::kForce;
  options.progress = options.tty = progress;
  options.stop = stop;
  const auto sweep = [&](const std::string& file, const std::string& name, const std::vector<Vary>& varies,
                         const std::string& dir) {
    SweepSpec spec;
    spec.file = paper_dir + "/" + file;
    spec.name = name;
    spec.varies = varies;
    spec.trials = trials;
    return RunSweep(spec, options, out_dir + "/" + dir);
  };
  std::string kd_values;
  for (const YAML::Node& v : paper["kd_values"]) kd_values += (kd_values.empty() ? "" : ",") + v.as<std::string>();
  log << "k_d sweep (Sec. 5.1, Fig. 5)\n";
  const SweepResult kd = sweep("kd_sweep.yaml", "", {ParseVary("control.k_d=" + kd_values)}, "kd_sweep");
  PrintSweepTable(kd.columns, kd.rows, log);
  runs.kd = kd.runs;
  for (const SweepRun& r : runs.kd) runs.by_kd[r.point.values[0]].push_back(r);
  for (const char* experiment : {"translational", "pivot"}) {
    for (const char* law : kLaws) {
      log << experiment << ", " << law << "\n";
      const SweepResult rows = sweep(std::string(experiment) + ".yaml", law, {}, std::string(experiment) + "/" + law);
      runs.tables[experiment][law] = Summarise(rows.runs);
      runs.faults += runs.tables[experiment][law].faults;
    }
  }
  runs.faults += Faults(runs.kd);
  for (const char* law : {"manual", "combined"}) {
    log << "far target (Sec. 6), " << law << "\n";
    const SweepResult far = sweep("far_target.yaml", law, {}, std::string("far_target/") + law);
    runs.faults += Faults(far.runs);
    for (const SweepRun& r : far.runs)
      if (r.ran) runs.far_travel_mm = std::max(runs.far_travel_mm, r.outcome.metrics.max_travel_mm);
  }
  return runs;
}

void WriteTables(std::ostream& md, const YAML::Node& paper, PaperRuns& runs, const FigureFiles& figs) {
  md << "## Tables I and II\n\n";
  int within = 0, predicted = 0;
  WriteTable(md, "Table I: translational VF (Sec. 5.2.1)", paper["table1"], runs.tables["translational"], &within,
             &predicted);
  WriteRatios(md, paper["table1"], runs.tables["translational"]);
  md << Images(figs, {"figures/fig4_", "figures/fig6_", "figures/fig7_", "figures/fig8_"});
  WriteTable(md, "Table II: rotational VF, pivot (Sec. 5.2.2)", paper["table2"], runs.tables["pivot"], &within,
             &predicted);
  WriteRatios(md, paper["table2"], runs.tables["pivot"]);
  md << "**Predicted cells within 2× of the paper: " << within << " of " << predicted
     << ".** The None rows are fitted (`scenarios/paper/calibration.yaml`, below); the manual and autonomous rows "
        "are predictions. ✓ within 2×, ✗ not. The limited-tick columns are the worst seed's share of ticks at which "
        "the controller's twist limits, or a joint's speed limit, held the command back (the paper's runs must stay "
        "under 5 %); the peak hand force and torque are the largest over the seeds.\n\n";
  md << Images(figs, {"figures/fig9_", "figures/fig10_", "figures/fig11_"});
}

void WriteKdSweep(std::ostream& md, const YAML::Node& paper, PaperRuns& runs, const FigureFiles& figs) {
  md << "## The k_d sweep (Sec. 5.1, Fig. 5)\n\n"
     << "Manual compensation from 6 mm above the target. Time until the position error first falls to half its "
        "start (\"never\" if it does not within the run), and the error at the end.\n\n"
     << "| k_d | time to halve (s) | final error (mm) | mean error (mm) | mean orientation error (deg) |\n|---|---|---|---|---|\n";
  for (const YAML::Node& v : paper["kd_values"]) {
    const std::vector<SweepRun>& g = runs.by_kd[v.as<std::string>()];
    std::vector<double> half, last;
    int never = 0;
    for (const SweepRun& r : g) {
      last.push_back(r.outcome.metrics.last_pos_mm);
      if (r.outcome.metrics.t_half_pos_s < 0) ++never;
      else half.push_back(r.outcome.metrics.t_half_pos_s);
    }
    const Row row = Summarise(g);
    md << "| " << v.as<std::string>() << " | "
       << (half.empty() ? std::string("never") : PlusMinus(Of(half), "%.2f") + (never ? " (" + std::to_string(never) + " never)" : ""))
       << " | " << PlusMinus(Of(last), "%.3f") << " | " << PlusMinus(row.pos, "%.3f") << " | "
       << PlusMinus(row.ori, "%.4f") << " |\n";
  }
  md << "\n" << Images(figs, {"figures/fig5_"});
}

void WriteFindings(std::ostream& md, const YAML::Node& paper, const PaperRuns& runs, int trials) {
  PaperSim sim;
  for (const auto& [experiment, rows] : runs.tables)
    for (const auto& [law, row] : rows) sim.tables[experiment][law] = {row.pos.mean, row.ori.mean};
  for (const auto& [kd_text, g] : runs.by_kd) {
    double first = 0, last = 0;
    for (const SweepRun& r : g) {
      first += r.outcome.metrics.first_pos_mm / static_cast<double>(g.size());
      last += r.outcome.metrics.last_pos_mm / static_cast<double>(g.size());
    }
    sim.kd_first_last_mm[std::stod(kd_text)] = {first, last};
  }
  sim.far_target_travel_mm = runs.far_travel_mm;
  const std::vector<Finding> findings = PaperFindings(sim, paper);
  int held = 0;
  for (const Finding& f : findings) held += f.holds;
  md << "## The paper's findings (Sec. 5–6)\n\n"
     << held << " of " << findings.size() << " hold. Each is tested in `tests/paper/` with the same band, and "
        "one that does not hold fails there, unless it is a deviation argued from evidence (`deviations` in "
        "`scenarios/paper/paper_values.yaml`, the argument in `scenarios/paper/README.md`), which is then tested to "
        "still not hold, with its evidence.\n\n"
     << "| finding | paper | sim | band | held |\n|---|---|---|---|---|\n";
  for (const Finding& f : findings)
    md << "| " << f.claim << " (Sec. " << f.section << "; `" << f.id << "`) | " << f.paper << " | "
       << Fmt("%.3f", f.value) << " | " << ShortestDecimal(f.lo) << " .. " << ShortestDecimal(f.hi) << " | "
       << (f.holds ? "held" : "**not held**") << " |\n";
  md << "\nSec. 6, the far target: " << trials << " seeds each of manual and combined "
     << "(`scenarios/paper/far_target.yaml`), the target 100 mm away, nobody pushing, the default sensor and "
        "dead-band; the TCP travelled at most " << Fmt("%.4f", runs.far_travel_mm) << " mm in 20 s.\n\n";
}

}  // namespace

bool ReproducePaper(const std::string& out_dir, int trials, int jobs, bool progress,
                    const std::atomic<bool>* stop, std::ostream& log, bool figures) {
  const std::string paper_dir = VFSIM_SOURCE_DIR "/scenarios/paper";
  const YAML::Node paper = YAML::LoadFile(PaperValuesPath());
  fs::create_directories(out_dir);
  PaperRuns runs = RunPaperExperiments(paper_dir, paper, out_dir, trials, jobs, progress, stop, log);

  FigureFiles figs;
  std::string render_error;
  if (figures && !(stop && stop->load())) {
    try {
      figs = WritePaperFigures(out_dir, log);
    } catch (const RenderError& e) {
      render_error = e.what();
    }
  }

  std::ofstream md(out_dir + "/REPORT.md");
  md << "# Reproduction of Castillo-Cruces & Wahrburg (2009)\n\n"
     << "Written by `vfsim reproduce` (vfsim " VFSIM_VERSION "), " << trials
     << " seeds per row, mean ± standard deviation over the seeds of each run's mean error (Eq. 19). "
     << "Scenarios: `scenarios/paper/`; how the paper was read and what was calibrated: "
     << "`scenarios/paper/README.md`. Runs that ended in a fault: " << runs.faults << ".\n\n";
  if (!render_error.empty())
    md << "**Figures and videos were not rendered on this machine:** " << render_error << "\n\n";
  else if (!figures)
    md << "Figures and videos were not rendered (`--no-figures`).\n\n";
  md << Images(figs, {"figures/fig1_"});
  WriteTables(md, paper, runs, figs);
  WriteKdSweep(md, paper, runs, figs);
  WriteFindings(md, paper, runs, trials);
  WriteCalibration(md, paper_dir);
  if (!figs.videos.empty()) {
    md << "## Videos\n\nRendered offscreen (OSMesa), 854x480 at 30 fps of simulated time, the scenarios' first "
          "seed:\n\n";
    for (const auto& [caption, file] : figs.videos) md << "- [" << caption << "](" << file << ")\n";
    md << "\n";
  }
  std::ifstream discussion(paper_dir + "/DISCUSSION.md");
  if (discussion) md << discussion.rdbuf();
  md.close();
  log << "wrote " << out_dir << "/REPORT.md\n";
  if (!render_error.empty()) throw RenderError(render_error + " (the tables are in REPORT.md)");
  return runs.faults == 0;
}

}  // namespace vfsim
