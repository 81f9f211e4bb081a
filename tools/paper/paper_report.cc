// Reproducing the paper: the runs, the tables, REPORT.md.
#include "tools/scenario/paper_values.h"
#include "tools/paper/paper_report.h"

#include "tools/paper/paper_figures.h"
#include "tools/paper/paper_findings.h"
#include "tools/paper/paper_ledger.h"
#include "tools/paper/paper_posterior.h"
#include "tools/paper/paper_runs.h"
#include "tools/experiment/calibration.h"
#include "tools/experiment/sensitivity.h"
#include "tools/experiment/stats.h"
#include "tools/experiment/sweep.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/text_file.h"
#include "tools/scenario/build_info.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace vfsim {

namespace fs = std::filesystem;


namespace {

const char* kLaws[] = {"none", "manual", "autonomous"};

bool Within2x(double sim, double paper) { return sim >= paper / 2 && sim <= paper * 2; }

// "no (0.0012 rad/s)" or "**3 of 5 seeds** (...)": the loop's high-frequency
// RMS (the larger block's, against its limit) and whether any seed rang.
std::string RingCell(const PaperRow& r) {
  const RingLimits limits;
  const bool angular = r.ring_angular_radps / limits.angular_radps >= r.ring_linear_mps / limits.linear_mps;
  const std::string rms = angular ? (Fixed(r.ring_angular_radps, 4) + " rad/s") : (Fixed(1e3 * r.ring_linear_mps, 2) + " mm/s");
  std::string cell = r.ringing ? "**" + std::to_string(r.ringing) + " seed(s)** (" + rms + ")" : "no (" + rms + ")";
  if (const ChatterRecord& c = r.worst_chatter; r.chatter > 0)
    cell += "; **chatter in " + std::to_string(r.chatter) + " seed(s)** (worst " +
            (c.angular ? Fixed(c.hf_rms, 3) + " rad/s on " + Fixed(c.command_rms, 3) + " rad/s"
                       : Fixed(c.hf_rms * 1e3, 1) + " mm/s on " + Fixed(c.command_rms * 1e3, 1) + " mm/s") +
            " at t = " + Fixed(c.t_s, 1) + " s, near " + Fixed(c.frequency_hz, 0) + " Hz)";
  else
    cell += "; no chatter";
  return cell;
}

// The table; counts the predicted cells (manual, autonomous) within 2x.
void WriteTable(std::ostream& md, const char* title, const std::map<std::string, PaperCell>& paper,
                const std::map<std::string, PaperRow>& sim,
                int* predicted_within, int* predicted) {
  md << "### " << title << "\n\n"
     << "| Control | pos. paper (mm) | pos. sim (mm) | sim/paper | ori. paper (deg) | ori. sim (deg) | sim/paper | "
        "twist-limited ticks | joint-speed-limited ticks | peak hand force / torque | ringing |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const char* law : kLaws) {
    const double pp = paper.at(law).pos_mm, po = paper.at(law).ori_deg;
    const PaperRow& r = sim.at(law);
    const bool fitted = std::string(law) == "none";
    const auto mark = [&](double s, double p) {
      if (fitted) return std::string(" (fit)");
      ++*predicted;
      const bool in = Within2x(s, p);
      *predicted_within += in;
      return std::string(in ? " ✓" : " ✗");
    };
    md << "| " << law << " | " << Fixed(pp, 4) << " | " << PlusMinus(r.pos, 4) << " | "
       << Fixed(r.pos.mean / pp, 2) << mark(r.pos.mean, pp) << " | " << Fixed(po, 4) << " | "
       << PlusMinus(r.ori, 4) << " | " << Fixed(r.ori.mean / po, 2) << mark(r.ori.mean, po) << " | "
       << (Fixed(100 * r.twist_limited, 1) + " %") << " | " << (Fixed(100 * r.speed_limited, 1) + " %") << " | "
       << (Fixed(r.hand_force_N, 1) + " N") << " / " << (Fixed(r.hand_torque_Nm, 2) + " N·m") << " | " << RingCell(r) << " |\n";
  }
  md << "\n";
}

// The paper's findings as ratios to the uncompensated row, paper beside sim.
void WriteRatios(std::ostream& md, const std::map<std::string, PaperCell>& paper, const std::map<std::string, PaperRow>& sim) {
  md << "| ratio to none | paper | sim |\n|---|---|---|\n";
  for (const char* law : {"manual", "autonomous"})
    for (const char* q : {"pos", "ori"}) {
      const bool pos = q[0] == 'p';
      const double p = pos ? paper.at(law).pos_mm / paper.at("none").pos_mm : paper.at(law).ori_deg / paper.at("none").ori_deg;
      const Stat& a = q[0] == 'p' ? sim.at(law).pos : sim.at(law).ori;
      const Stat& b = q[0] == 'p' ? sim.at("none").pos : sim.at("none").ori;
      md << "| " << law << ", " << (q[0] == 'p' ? "position" : "orientation") << " | " << Fixed(p, 3)
         << " | " << Fixed(a.mean / b.mean, 3) << " |\n";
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

// The committed fit and the cross-checks: their values, each against its
// range (a value within 2 % of a bound flagged), and residuals.
void WriteFitFile(std::ostream& md, const std::string& path, const YAML::Node& calibration) {
  const FitFile fit = ReadFit(path);
  md << "`" << fs::path(path).filename().string() << "`, written by `" << fit.command << "` (" << fit.evaluations
     << " evaluations, objective " << Fixed(fit.objective, 4) << ").\n\n";
  md << "| value | where | how | range | value | at a bound |\n|---|---|---|---|---|---|\n";
  for (const YAML::Node& f : calibration["fixed"])
    md << "| `" << f["key"].as<std::string>() << "` | every experiment | fixed: " << f["basis"].as<std::string>()
       << " | | " << Significant(f["value"].as<double>(), 4) << " | |\n";
  for (const FitFile::Parameter& p : fit.parameters) {
    md << "| `" << p.key << "` | " << (p.experiment.empty() ? "every experiment" : p.experiment) << " | fitted | "
       << ShortestDecimal(p.min) << " .. " << ShortestDecimal(p.max) << " | " << Significant(p.value, 4) << " | "
       << (p.at_bound == "no" ? std::string("no")
           : UnidentifiedAtBound(p.moves_targets_by)
               ? "**at its " + p.at_bound + "**, unidentified: a tenth of its range inward moves no target by 1 % (" +
                     Fixed(100 * p.moves_targets_by, 2) + " %), so these rows do not fix it"
               : "**at its " + p.at_bound + "**: the model cannot reach this row inside its range" +
                     (p.moves_targets_by >= 0 ? " (a tenth of its range inward moves a target by " +
                                                    Fixed(100 * p.moves_targets_by, 0) + " %)"
                                              : std::string()) +
                     "; `scenarios/paper/DISCUSSION.md` says which mechanism")
       << " |\n";
  }
  for (const FitFile::Chosen& v : fit.chosen) {
    std::string rows, among;
    for (const std::string& r : v.rows) rows += (rows.empty() ? "" : ", ") + r;
    for (double a : v.among) among += (among.empty() ? "" : ", ") + ShortestDecimal(a);
    md << "| `" << v.key << "` | " << rows << " | chosen on the None rows: " << v.basis << " | among " << among
       << " | " << Significant(v.value, 4) << " | |\n";
  }
  md << "\n";
  md << "| row | metric | paper | sim | sim/paper | fitted or predicted |\n|---|---|---|---|---|---|\n";
  for (const auto* list : {&fit.residuals, &fit.checks})
    for (const FitFile::Row& r : *list)
      md << "| " << r.experiment << " " << r.name << " | " << r.metric << " | " << Fixed(r.target, 4) << " | "
         << Fixed(r.sim, 4) << " | " << Fixed(r.ratio, 2) << " | "
         << (list == &fit.residuals ? "fitted" : "predicted") << " |\n";
  md << "\n";
}

// The findings that are evidence and those by construction, and how many of each hold.
struct FindingCount {
  int evidence = 0, evidence_held = 0, construction = 0, construction_held = 0;
};
FindingCount CountFindings(const std::vector<Finding>& findings) {
  FindingCount c;
  for (const Finding& f : findings) {
    (f.by_construction.empty() ? c.evidence : c.construction) += 1;
    (f.by_construction.empty() ? c.evidence_held : c.construction_held) += f.holds;
  }
  return c;
}

// Each reading of the paper's equations beside the others: its reading, its
// fit's free values against the None cells they are fitted on, and what the
// 12 cells and the findings come to (readings[0] is the scenarios' own).
void WriteReadings(std::ostream& md, const PaperValues& paper, const std::string& paper_dir,
                   const std::vector<std::pair<PaperReading, PaperRuns>>& readings) {
  md << "## The readings\n\n"
     << "Where the paper writes an equation explicitly, the scenarios follow it as written; where we read it "
        "otherwise, our reading is run beside it, each with its own fit on the None rows and nothing else changed "
        "(`scenarios/paper/README.md`, \"The paper's equations as written\", lists every place the two differ and "
        "why). The first row is the scenarios' own, the tables above.\n\n"
     << "| reading | how it reads Eq. 11–16 | fit | fitted or chosen on the None rows | None pos / ori, Table I | "
        "Table II | manual pos / ori, Table I | Table II | autonomous pos / ori, Table I | Table II | predicted "
        "within 2× | findings held (evidence) | by construction | runs that rang / chattered |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  // What the scenarios themselves say of each key another reading reads otherwise.
  std::string own;
  {
    const YAML::Node resolved = LoadScenario(paper_dir + "/pivot.yaml", "none", {}, {}).resolved;
    std::set<std::string> keys;
    for (const auto& [reading, runs] : readings)
      if (!reading.dir.empty())
        for (const CalibrationReading& g : LoadCalibration(paper_dir + "/" + reading.calibration).reading)
          if (keys.insert(g.key).second)
            own += (own.empty() ? "" : ", ") + ("`" + g.key + ": " + NodeAt(resolved, g.key).Scalar() + "`");
  }
  for (const auto& [reading, runs] : readings) {
    const Calibration cal = LoadCalibration(paper_dir + "/" + reading.calibration);
    std::string how;
    for (const CalibrationReading& g : cal.reading) how += (how.empty() ? "" : ", ") + ("`" + g.key + ": " + g.value + "`");
    if (how.empty()) how = "as written (the scenarios' own: " + own + ")";
    const FitFile fit = ReadFit(cal.output);
    const std::size_t fitted = fit.parameters.size(), chosen = fit.chosen.size();
    md << "| " << reading.name << " | " << how << " | `" << fs::path(cal.output).filename().string()
       << "`, objective " << Fixed(fit.objective, 3) << " | " << fitted + chosen << " (" << fitted << " fitted, "
       << chosen << " chosen) on " << fit.residuals.size() << " |";
    int within = 0, predicted = 0;
    for (const char* law : kLaws)
      for (const char* table : {"table1", "table2"}) {
        const std::string experiment = std::string(table) == "table1" ? "translational" : "pivot";
        const PaperCell& p = paper.Table(table).at(law);
        const PaperRow& r = runs.rows.at(experiment).at(law);
        md << " " << Fixed(r.pos.mean / p.pos_mm, 2) << " / " << Fixed(r.ori.mean / p.ori_deg, 2) << " |";
        if (std::string(law) != "none")
          predicted += 2, within += Within2x(r.pos.mean, p.pos_mm) + Within2x(r.ori.mean, p.ori_deg);
      }
    const FindingCount n = CountFindings(PaperFindings(runs.sim, paper));
    int runs_total = 0, rang = 0, chattered = 0;
    for (const auto& [experiment, laws] : runs.rows)
      for (const auto& [law, row] : laws) runs_total += row.pos.n, rang += row.ringing, chattered += row.chatter;
    md << " " << within << " of " << predicted << " | " << n.evidence_held << " of " << n.evidence << " | "
       << n.construction_held << " of " << n.construction << " | " << rang << " / " << chattered << " of "
       << runs_total << " |\n";
  }
  md << "\nThe cells are sim/paper, mean over the seeds; the None cells are fitted, the rest predicted. A free "
        "value is one fitted or chosen on the None rows, and each reading fits the same ones; the ledger below counts the chosen values that are not.\n\n";
}

}  // namespace

void WriteCalibration(std::ostream& md, const std::string& paper_dir) {
  md << "## Calibration\n\n"
     << "Fitted on the None rows only (`scenarios/paper/calibration.yaml`, protocol `paper`, enforced by "
        "`vfsim calibrate`): robot and servo values shared by both experiments, the hand's within their documented "
        "human ranges, no controller setting fitted; the one controller value the paper leaves open, the c_V of "
        "no and autonomous compensation, chosen among candidates each refitted on the None rows. The paper's "
        "scenarios read the result, ";
  WriteFitFile(md, paper_dir + "/fitted.yaml", YAML::LoadFile(paper_dir + "/calibration.yaml"));
  for (const char* cross : {"crosscheck_table1", "crosscheck_table2"}) {
    const std::string path = paper_dir + "/" + cross + ".fit.yaml";
    if (!fs::exists(path)) continue;
    md << "**Cross-check**: the same knobs, the hand's bias shared, fitted on one table's None row and used to "
          "predict the other's: ";
    WriteFitFile(md, path, YAML::LoadFile(paper_dir + "/" + cross + ".yaml"));
  }
}

namespace {

void WriteTables(std::ostream& md, const PaperValues& paper, PaperRuns& runs, const FigureFiles& figs) {
  md << "## Tables I and II\n\n";
  int within = 0, predicted = 0;
  WriteTable(md, "Table I: translational VF (Sec. 5.2.1)", paper.table1, runs.rows["translational"], &within,
             &predicted);
  WriteRatios(md, paper.table1, runs.rows["translational"]);
  md << Images(figs, {"figures/fig4_", "figures/fig6_", "figures/fig7_", "figures/fig8_"});
  WriteTable(md, "Table II: rotational VF, pivot (Sec. 5.2.2)", paper.table2, runs.rows["pivot"], &within,
             &predicted);
  WriteRatios(md, paper.table2, runs.rows["pivot"]);
  md << "**Predicted cells within 2× of the paper: " << within << " of " << predicted
     << ".** The None rows are fitted (`scenarios/paper/calibration.yaml`, below); the manual and autonomous rows "
        "are predictions. ✓ within 2×, ✗ not. The limited-tick columns are the worst seed's share of ticks at which "
        "the controller's twist limits, or a joint's speed limit, held the command back (the paper's runs must stay "
        "under 5 %); the peak hand force and torque are the largest over the seeds. *Ringing*: the seeds whose "
        "commanded twist carried more than 2 % of the twist limit (2 mm/s, 0.01 rad/s) as RMS above 20 Hz in most "
        "0.5 s windows (`loop.ring`), and the largest such RMS over the seeds; no paper run may ring. *Chatter*: the "
        "seeds with a 0.5 s window whose commanded twist carried, above 20 Hz, more than that limit and more than half "
        "the command's own RMS in the window (a buzz a hand on the handle feels, however brief), with the worst "
        "window; no paper run may chatter.\n\n";
  md << Images(figs, {"figures/fig9_", "figures/fig10_", "figures/fig11_"});
}

void WriteKdSweep(std::ostream& md, const PaperValues& paper, PaperRuns& runs, const FigureFiles& figs) {
  md << "## The k_d sweep (Sec. 5.1, Fig. 5)\n\n"
     << "Manual compensation from 6 mm above the target. Time until the position error first falls to half its "
        "start (\"never\" if it does not within the run), and the error at the end; ringing as in the tables "
        "above. As written, Eq. 15's one 6-D D_e gives the angular block a loop gain of c_U_angular k_d / (1 - k_d) "
        "|gamma| per radian, past the 200 Hz loop's bound near k_d = 1: that ringing is recorded, and argued with the "
        "coupling (`scenarios/paper/README.md`, \"The findings not reproduced\").\n\n"
     << "| k_d | time to halve (s) | final error (mm) | mean error (mm) | mean orientation error (deg) | ringing |\n"
        "|---|---|---|---|---|---|\n";
  for (const std::string& v : paper.kd_values) {
    const std::vector<SweepRun>& g = runs.by_kd[v];
    std::vector<double> half, last;
    int never = 0;
    for (const SweepRun& r : g) {
      last.push_back(r.outcome.metrics.last_pos_mm);
      if (r.outcome.metrics.t_half_pos_s < 0) ++never;
      else half.push_back(r.outcome.metrics.t_half_pos_s);
    }
    const PaperRow row = Summarise(g);
    md << "| " << v << " | "
       << (half.empty() ? std::string("never") : PlusMinus(Of(half), 2) + (never ? " (" + std::to_string(never) + " never)" : ""))
       << " | " << PlusMinus(Of(last), 3) << " | " << PlusMinus(row.pos, 3) << " | "
       << PlusMinus(row.ori, 4) << " | " << RingCell(row) << " |\n";
  }
  md << "\n" << Images(figs, {"figures/fig5_"});
}

void WriteFindings(std::ostream& md, const PaperValues& paper, const PaperRuns& runs, int trials,
                   const std::vector<std::pair<PaperReading, PaperRuns>>& others) {
  const std::vector<Finding> findings = PaperFindings(runs.sim, paper);
  const FindingCount count = CountFindings(findings);
  md << "## The paper's findings (Sec. 5–6)\n\n"
     << "**" << count.evidence_held << " of the " << count.evidence << " findings that are evidence hold**; "
     << count.construction << " more are findings by construction (marked ◇: they hold by how the law or "
        "the set-up is written, whatever the simulation does, the reason beside each, and are not counted as "
        "evidence; "
     << count.construction_held << " of them held). Every sentence of Sec. 5 and 6 that states a number, "
        "a ratio, an ordering, a shape or a comparison is a finding (`tools/paper/paper_findings.cc`; the sentences "
        "read and left out, and why, in `scenarios/paper/README.md`). Each is tested in `tests/paper/` with the same "
        "band, and one that does not hold fails there, unless it is a deviation argued from evidence (`deviations` in "
        "`scenarios/paper/paper_values.yaml`, the argument in `scenarios/paper/README.md`), which is then tested to "
        "still not hold. Ratios are of the rows' means over "
     << trials << " seeds; correlations and trends are per seed, then averaged.\n\n"
     << "| # | the paper (Sec.) | measure | paper | sim | band | held |";
  std::vector<std::map<std::string, Finding>> other;  // each other reading's, by id
  for (const auto& [reading, r] : others) {
    md << " " << reading.name << " (The readings) |";
    other.emplace_back();
    for (const Finding& f : PaperFindings(r.sim, paper)) other.back()[f.id] = f;
  }
  md << "\n|---|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < others.size(); ++i) md << "---|";
  md << "\n";
  int n = 0;
  for (const Finding& f : findings) {
    const std::string band = f.hi >= 1e299 ? "≥ " + ShortestDecimal(f.lo)
                             : f.lo <= -1e299 ? "≤ " + ShortestDecimal(f.hi)
                             : f.lo == f.hi ? "= " + ShortestDecimal(f.lo)
                                            : Significant(f.lo, 3) + " .. " + Significant(f.hi, 3);
    md << "| " << ++n << " | “" << f.quote << "” (" << f.section << "; `" << f.id << "`) | " << f.measure << " | "
       << f.paper << " | " << Fixed(f.value, 3) << " | " << band << " | "
       << (f.holds ? "held" : paper.Deviates(f.id) ? "**not held** (argued)" : "**not held**")
       << (f.by_construction.empty() ? "" : " ◇ by construction: " + f.by_construction) << " |";
    for (const std::map<std::string, Finding>& o : other) {
      const auto it = o.find(f.id);
      md << " " << (it == o.end() ? std::string("—") : Fixed(it->second.value, 3) + (it->second.holds ? " held" : " not held"))
         << " |";
    }
    md << "\n";
  }
  const auto travel = [&](const char* law) {
    const auto it = runs.sim.far_travel_mm.find(law);
    return it == runs.sim.far_travel_mm.end() ? -1.0 : it->second;
  };
  md << "\nSec. 6, the far target: " << trials << " seeds each of manual, combined and autonomous "
     << "(`scenarios/paper/far_target.yaml`), the target 100 mm away, nobody pushing, the default sensor and "
        "dead-band; in 20 s the TCP travelled at most " << Fixed(travel("manual"), 4) << " mm (manual), "
     << Fixed(travel("combined"), 4) << " mm (combined) and " << Fixed(travel("autonomous"), 1)
     << " mm (autonomous).\n\n";
}

// The committed sensitivity study (scenarios/paper/sensitivity.fit.yaml):
// the table, and its heat map among the figures.
// The worked user study (examples/study/, vfsim study): its analysis and its
// power table, as `vfsim study` wrote them into out_dir/study/ (absent: none).
void WriteStudy(std::ostream& md, const std::string& out_dir) {
  const std::string power = out_dir + "/study/power/power.md";
  if (!fs::exists(power) || !fs::exists(out_dir + "/study/run/analysis.md")) return;
  md << "## A user study of the paper's comparison\n\n"
        "The paper compares its laws on one trial of one person. `examples/study/compensation.yaml` runs the "
        "comparison as a study: simulated participants, each a scripted hand drawn from the documented human "
        "ranges, both tasks under none, manual and autonomous compensation in a balanced Latin-square order "
        "([analysis](study/run/analysis.md)). The power table asks what it would have taken to show Table I's "
        "differences with more than one person: the share of repeated simulated studies whose Holm-corrected "
        "paired tests find each difference, per number of participants "
        "([power](study/power/power.md), `examples/study/power_translational.yaml`). What it does not say: the "
        "simulated people vary only as the hand model's ranges let them, each drawn uniformly within its range; "
        "a real population's spread, and a person's change from trial to trial, are not in it. It is a planning "
        "estimate for a study to book, not a finding of the paper's.\n\n";
  std::ifstream in(power);
  bool table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| task", 0) == 0) table = true;
    if (table && line.rfind("|", 0) != 0) break;
    if (table) md << line << "\n";
  }
  md << "\n";
}

void WriteSensitivity(std::ostream& md, const std::string& paper_dir, const std::string& out_dir, bool figures,
                      std::ostream& log) {
  const std::string path = paper_dir + "/sensitivity.fit.yaml";
  if (!fs::exists(path)) return;
  const FitFile fit = ReadFit(path);
  const std::vector<SensitivityCell> cells = SensitivityOf(fit);
  if (cells.empty()) return;
  md << "## Sensitivity\n\n"
     << "How much each of the 12 cells moves with each value a reader could doubt, fitted and fixed alike: "
        "d ln(cell) / d ln(value) by central differences (±10 %; the delay ±1 step) about the cell's own value as "
        "fitted, the seeds held (`scenarios/paper/sensitivity.yaml`, written by `"
     << fit.command
     << "`). 1 means the cell grows in proportion; \"from 0\": the value is 0 as fitted, and the entry is "
        "ln(cell at the step / cell at 0) for the step given; n/a: the cell's own value is 0 (c_V under manual).\n\n";
  std::vector<std::string> keys, columns;
  std::map<std::pair<std::string, std::string>, const SensitivityCell*> at;
  const auto column = [](const SensitivityCell& c) {
    return c.cell.experiment.substr(0, 5) + " " + c.cell.name.substr(0, 4) + " " + (c.cell.metric == "mean_pos_mm" ? "pos" : "ori");
  };
  for (const SensitivityCell& c : cells) {
    if (std::find(keys.begin(), keys.end(), c.key) == keys.end()) keys.push_back(c.key);
    if (std::find(columns.begin(), columns.end(), column(c)) == columns.end()) columns.push_back(column(c));
    at[{c.key, column(c)}] = &c;
  }
  md << "| value (as fitted) |";
  for (const std::string& c : columns) md << " " << c << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << "\n";
  for (const std::string& k : keys) {
    md << "| `" << k << "` |";
    for (const std::string& c : columns) {
      const SensitivityCell* s = at.count({k, c}) ? at[{k, c}] : nullptr;
      md << " " << (!s || s->how.rfind("n/a", 0) == 0 ? std::string("n/a")
                                                      : SignedFixed(s->elasticity, 2) + (s->how == "from 0" ? "°" : ""))
         << " |";
    }
    md << "\n";
  }
  md << "\n° from 0, one-sided.\n\n";
  if (figures) {
    try {
      const auto robot = LoadRobot(LoadScenario(paper_dir + "/pivot.yaml", "none", {}));
      DrawSensitivityMap(out_dir + "/figures/sensitivity.png", "Sensitivity of the 12 cells, d ln(cell) / d ln(value)",
                         cells, *robot);
      md << "![Sensitivity heat map](figures/sensitivity.png)\n\n*The table above as a heat map*\n\n";
      log << "  figures/sensitivity.png\n";
    } catch (const RenderError& e) {
      md << "(The heat map was not drawn: " << e.what() << ")\n\n";
    }
  }
}


}  // namespace

bool ReproducePaper(const std::string& out_dir, int trials, int jobs, bool progress,
                    const std::atomic<bool>* stop, std::ostream& log, bool figures, const PosteriorRun& posterior) {
  const std::string paper_dir = SourceDir() + "/scenarios/paper";
  const PaperValues paper = ReadPaperValues(PaperValuesPath());
  fs::create_directories(out_dir);
  if (posterior.run) {
    RunPosterior(paper_dir, ReadPosteriorStudy(paper_dir + "/posterior.yaml"), jobs, out_dir + "/posterior",
                 posterior.resume, posterior.shard, progress, stop, log);
    if (posterior.shard.count > 1 || (stop && stop->load())) return true;
  }
  const std::string people = fs::exists(out_dir + "/posterior/people.csv")
                                 ? out_dir + "/posterior/people.csv"
                                 : SourceDir() + "/results/posterior/people.csv";
  // The renders rerun the scenarios, as processes of their own, while the tables run.
  std::unique_ptr<PaperFigures> renders;
  std::string render_error;
  if (figures) {
    try {
      renders = std::make_unique<PaperFigures>(out_dir, jobs, stop);
    } catch (const RenderError& e) {
      render_error = e.what();
    }
  }
  PaperRuns runs = RunPaperMatrix(paper_dir, trials, jobs, out_dir, progress, stop, log);
  std::vector<std::pair<PaperReading, PaperRuns>> readings;
  for (const PaperReading& r : PaperReadings()) {
    if (stop && stop->load()) break;
    if (r.dir.empty()) continue;  // the scenarios' own: `runs`
    log << "the reading '" << r.name << "' (" << r.calibration << ")\n";
    readings.emplace_back(r, RunPaperMatrix(paper_dir, trials, jobs, out_dir + "/" + r.dir, progress, stop, log,
                                            ReadingSets(paper_dir, r)));
    runs.faults += readings.back().second.faults;
  }

  FigureFiles figs;
  if (renders && !(stop && stop->load())) {
    try {
      figs = renders->Finish(log);
    } catch (const RenderError& e) {
      render_error = e.what();
    }
  }
  renders.reset();

  std::ostringstream md;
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
  WriteFindings(md, paper, runs, trials, readings);
  if (!(stop && stop->load())) {
    readings.insert(readings.begin(), {PaperReadings().front(), runs});
    WriteReadings(md, paper, paper_dir, readings);
  }
  {
    std::map<std::string, double> fit_cells;  // the tables' cells, as the posterior names them
    for (const auto& [experiment, rows] : runs.rows)
      for (const auto& [law, row] : rows) {
        fit_cells[experiment + "/" + law + "/pos"] = row.pos.mean;
        fit_cells[experiment + "/" + law + "/ori"] = row.ori.mean;
      }
    WritePosterior(md, paper_dir, paper, people, fit_cells);
  }
  WriteCalibration(md, paper_dir);
  WriteLedger(md, paper_dir);
  WriteSensitivity(md, paper_dir, out_dir, figures && render_error.empty(), log);
  WriteStudy(md, out_dir);
  if (!figs.videos.empty()) {
    md << "## Videos\n\nRendered offscreen (OSMesa), 854x480 at 30 fps of simulated time, shadowed, the scenarios' first "
          "seed:\n\n";
    for (const auto& [caption, file] : figs.videos) md << "- [" << caption << "](" << file << ")\n";
    md << "\n";
  }
  std::ifstream discussion(paper_dir + "/DISCUSSION.md");
  if (discussion) md << discussion.rdbuf();
  WriteTextFile(out_dir + "/REPORT.md", md.str());
  log << "wrote " << out_dir << "/REPORT.md\n";
  if (!render_error.empty()) throw RenderError(render_error + " (the tables are in REPORT.md)");
  return runs.faults == 0;
}

}  // namespace vfsim
