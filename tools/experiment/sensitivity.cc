// Central differences of the cells in the logarithms, seeds held.
#include "tools/experiment/sensitivity.h"

#include "tools/scenario/text_file.h"

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "sim/render/heat_map.h"
#include "tools/experiment/csv.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/parallel.h"
#include "tools/scenario/scenario_reader.h"

namespace vfsim {

namespace {

// One run of the study: a cell group's scenario at a knob's value and a seed.
struct Job {
  std::size_t cell;  // the first cell of its group (the others share the run)
  std::size_t knob;
  double value;
  std::uint64_t seed;
  RunMetrics metrics;
  bool completed = false;
};

}  // namespace

std::vector<SensitivityCell> MeasureSensitivity(const Calibration& c, const FitSets& fit_sets, int jobs,
                                                const std::atomic<bool>* stop, std::ostream& log) {
  std::vector<CalibrationTarget> cells = c.targets;
  cells.insert(cells.end(), c.checks.begin(), c.checks.end());
  std::vector<SensitivityCell> out;
  std::vector<Job> runs;
  // The runs of a cell's group (its scenario, variant and experiment) at a
  // value and seed: one run gives its position and orientation cells.
  std::map<std::string, std::size_t> run_of;
  const auto group = [&](const CalibrationTarget& t) { return t.scenario + "\n" + t.name + "\n" + t.experiment; };
  const auto run_key = [&](std::size_t cell, std::size_t knob, double v, std::uint64_t seed) {
    return group(cells[cell]) + "\n" + std::to_string(knob) + "\n" + ShortestDecimal(v) + "\n" + std::to_string(seed);
  };
  const auto need = [&](std::size_t cell, std::size_t knob, double v) {
    for (std::uint64_t seed : c.seeds)
      if (run_of.emplace(run_key(cell, knob, v, seed), runs.size()).second) runs.push_back({cell, knob, v, seed, {}, false});
  };
  for (std::size_t k = 0; k < c.sensitivity.size(); ++k) {
    const SensitivityKnob& knob = c.sensitivity[k];
    for (std::size_t i = 0; i < cells.size(); ++i) {
      SensitivityCell sc;
      sc.key = knob.key;
      sc.cell = cells[i];
      sc.value = ScenarioValue(cells[i].scenario, cells[i].name, fit_sets(cells[i].experiment, c.seeds[0]), knob.key);
      if (knob.integer) {
        sc.minus = sc.value - 1, sc.plus = sc.value + 1, sc.how = "central";
        if (sc.minus <= 0) sc.minus = sc.value, sc.how = sc.value > 0 ? "one-sided" : "from 0";
      } else if (sc.value != 0) {
        sc.minus = sc.value * (1 - knob.step), sc.plus = sc.value * (1 + knob.step), sc.how = "central";
      } else if (knob.step_abs > 0) {
        sc.minus = 0, sc.plus = knob.step_abs, sc.how = "from 0";
      } else {
        sc.how = "n/a: 0 here";
      }
      if (sc.how.rfind("n/a", 0) != 0) need(i, k, sc.minus), need(i, k, sc.plus);
      out.push_back(sc);
    }
  }
  log << "sensitivity: " << c.sensitivity.size() << " value(s) x " << cells.size() << " cell(s), " << runs.size()
      << " runs\n";
  ParallelFor(runs.size(), jobs, stop, [&](std::size_t i) {
    Job& j = runs[i];
    const CalibrationTarget& t = cells[j.cell];
    std::vector<std::string> sets = fit_sets(t.experiment, j.seed);
    sets.push_back(c.sensitivity[j.knob].key + "=" + ShortestDecimal(j.value));
    const Scenario s = LoadScenario(t.scenario, t.name, sets);
    const RunOutcome o = RunInMemory(s, *LoadRobot(s), stop);
    j.metrics = o.metrics;
    j.completed = o.result.status == RunStatus::kCompleted;
  });
  for (std::size_t k = 0, n = 0; k < c.sensitivity.size(); ++k) {
    for (std::size_t i = 0; i < cells.size(); ++i, ++n) {
      SensitivityCell& sc = out[n];
      if (sc.how.rfind("n/a", 0) == 0) continue;
      const auto mean_at = [&](double v, bool* ok) {
        double sum = 0;
        for (std::uint64_t seed : c.seeds) {
          const Job& j = runs[run_of.at(run_key(i, k, v, seed))];
          *ok = *ok && j.completed;
          sum += TargetMetric(j.metrics, sc.cell.metric);
        }
        return sum / static_cast<double>(c.seeds.size());
      };
      bool ok = true;
      sc.cell_minus = mean_at(sc.minus, &ok);
      sc.cell_plus = mean_at(sc.plus, &ok);
      if (!ok || !(sc.cell_minus > 0) || !(sc.cell_plus > 0)) {
        sc.how = ok ? "n/a: a zero error" : "n/a: a run faulted";
        continue;
      }
      sc.elasticity = sc.how == "from 0" ? std::log(sc.cell_plus / sc.cell_minus)
                                         : std::log(sc.cell_plus / sc.cell_minus) / std::log(sc.plus / sc.minus);
    }
  }
  return out;
}

namespace {

// A cell's column label, "translational / none / pos" (a line each).
std::string CellName(const CalibrationTarget& t) {
  return t.experiment + " / " + t.name + " / " + (t.metric == "mean_pos_mm" ? "pos" : "ori");
}

}  // namespace

std::vector<SensitivityCell> SensitivityOf(const FitFile& fit) {
  std::vector<SensitivityCell> cells;
  for (const FitFile::Sensitivity& n : fit.sensitivity) {
    SensitivityCell c;
    c.key = n.key;
    c.cell.experiment = n.experiment;
    c.cell.name = n.name;
    c.cell.metric = n.metric;
    c.value = n.value;
    c.minus = n.minus;
    c.plus = n.plus;
    c.cell_minus = n.cell_minus;
    c.cell_plus = n.cell_plus;
    c.elasticity = n.elasticity;
    c.how = n.how;
    cells.push_back(c);
  }
  return cells;
}

void WriteSensitivityCsv(const std::string& path, const std::vector<SensitivityCell>& cells) {
  std::ostringstream csv;
  csv << "key,experiment,name,metric,value,minus,plus,cell_minus,cell_plus,elasticity,how\n";
  for (const SensitivityCell& s : cells)
    csv << CsvField(s.key) << "," << CsvField(s.cell.experiment) << "," << CsvField(s.cell.name) << "," << s.cell.metric
        << "," << ShortestDecimal(s.value)
        << "," << ShortestDecimal(s.minus) << "," << ShortestDecimal(s.plus) << "," << ShortestDecimal(s.cell_minus) << ","
        << ShortestDecimal(s.cell_plus) << "," << ShortestDecimal(s.elasticity) << "," << CsvField(s.how) << "\n";
  WriteTextFile(path, csv.str());
}

void DrawSensitivityMap(const std::string& png, const std::string& title, const std::vector<SensitivityCell>& cells,
                        const RobotModel& robot) {
  if (cells.empty()) return;
  HeatMap map;
  map.heading = title;
  map.note = "d ln(cell) / d ln(value), seeds held; one-sided from 0: ln(cell at the step / cell at 0); n/a: the "
             "cell's own value is 0";
  std::map<std::string, std::size_t> row_of, col_of;
  for (const SensitivityCell& s : cells) {
    if (row_of.emplace(s.key, map.rows.size()).second) map.rows.push_back(s.key);
    if (col_of.emplace(CellName(s.cell), map.columns.size()).second) map.columns.push_back(CellName(s.cell));
  }
  map.values.assign(map.rows.size(), std::vector<double>(map.columns.size(), NAN));
  for (const SensitivityCell& s : cells)
    if (s.how.rfind("n/a", 0) != 0) map.values[row_of[s.key]][col_of[CellName(s.cell)]] = s.elasticity;
  // Columns as wide as their widest line of label, rows' labels as wide as
  // theirs: measured in the font first.
  int column = 0, label = 0;
  {
    OffscreenRenderer probe(robot.m(), 64, 64, RenderLook{false, false, 0, 150});
    for (const std::string& c : map.columns) {
      std::string rest = c;
      for (std::size_t cut; (cut = rest.find(" / ")) != std::string::npos; rest = rest.substr(cut + 3))
        column = std::max(column, TextWidth(probe.context(), rest.substr(0, cut)));
      column = std::max(column, TextWidth(probe.context(), rest));
    }
    for (const std::string& k : map.rows) label = std::max(label, TextWidth(probe.context(), k));
  }
  const int width = std::max(1400, label + 60 + (column + 24) * static_cast<int>(map.columns.size()));
  const int height = 200 + 44 * static_cast<int>(map.rows.size());
  OffscreenRenderer r(robot.m(), width, height, RenderLook{false, false, 0, 150});
  WritePng(png, r.width(), r.height(), DrawHeatMap(&r, map));
}

}  // namespace vfsim
