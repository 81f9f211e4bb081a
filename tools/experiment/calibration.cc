// Fitting scenario knobs to target errors: NLopt over the knobs' unit box.
#include "tools/scenario/paper_values.h"
#include "tools/experiment/calibration.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "sim/render/plot.h"
#include "tools/experiment/csv.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/parallel.h"
#include "tools/experiment/sensitivity.h"
#include "tools/scenario/scenario.h"
#include "tools/scenario/file_kind.h"
#include "tools/scenario/fit_file.h"
#include "tools/scenario/text_file.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/scenario_schema.h"

namespace vfsim {

namespace fs = std::filesystem;

std::string AtBound(const CalibrationKnob& k, double v) {
  const double margin = 0.02 * (k.hi - k.lo);
  return v <= k.lo + margin ? "min" : v >= k.hi - margin ? "max" : "";
}

namespace {

struct Evaluation {
  std::vector<double> x;
  double objective = 0;
  std::vector<TargetResult> targets, checks;
};

// Runs every target (and check) at x, seeds in parallel.
// The models of the fit's runs, one per distinct robot section, shared
// read-only by the runs of every point (as a sweep shares them).
struct RobotCache {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const RobotModel>> models;
  std::shared_ptr<const RobotModel> For(const Scenario& s) {
    YAML::Emitter e;
    e << s.resolved["robot"];
    std::lock_guard<std::mutex> lock(mutex);
    std::shared_ptr<const RobotModel>& slot = models[e.c_str()];
    if (!slot) slot = LoadRobot(s);
    return slot;
  }
};

Evaluation Evaluate(const Calibration& c, const std::vector<FitParameter>& params, const std::vector<double>& x,
                    bool with_checks, int jobs, RobotCache* robots, const std::atomic<bool>* stop) {
  Evaluation ev;
  ev.x = x;
  // One run per scenario variant, experiment and seed: a row's position and
  // orientation targets read the same run.
  struct Run {
    const CalibrationTarget* t;
    std::uint64_t seed;
    RunMetrics metrics;
    bool completed = false;
  };
  std::vector<Run> runs;
  std::map<std::string, std::size_t> run_of;
  const auto key_of = [](const CalibrationTarget& t, std::uint64_t seed) {
    return t.scenario + "\n" + t.name + "\n" + t.experiment + "\n" + std::to_string(seed);
  };
  const auto add = [&](const std::vector<CalibrationTarget>& list) {
    for (const CalibrationTarget& t : list)
      for (std::uint64_t seed : c.seeds)
        if (run_of.emplace(key_of(t, seed), runs.size()).second) runs.push_back({&t, seed, {}, false});
  };
  add(c.targets);
  if (with_checks) add(c.checks);
  ParallelFor(runs.size(), jobs, stop, [&](std::size_t i) {
    Run& run = runs[i];
    const Scenario s = LoadScenario(run.t->scenario, run.t->name, PointSets(c, params, x, run.t->experiment, run.seed));
    const std::shared_ptr<const RobotModel> robot = robots->For(s);
    const RunOutcome o = RunInMemory(s, *robot, stop);
    run.metrics = o.metrics;
    run.completed = o.result.status == RunStatus::kCompleted;
  });
  const auto gather = [&](const std::vector<CalibrationTarget>& list, std::vector<TargetResult>* out) {
    for (const CalibrationTarget& t : list) {
      TargetResult r{t, 0, 0, true};
      std::vector<double> v;
      for (std::uint64_t seed : c.seeds) {
        const Run& run = runs[run_of.at(key_of(t, seed))];
        v.push_back(TargetMetric(run.metrics, t.metric));
        r.completed = r.completed && run.completed;
      }
      for (double a : v) r.sim += a / static_cast<double>(v.size());
      for (double a : v) r.sim_std += (a - r.sim) * (a - r.sim);
      r.sim_std = v.size() > 1 ? std::sqrt(r.sim_std / static_cast<double>(v.size() - 1)) : 0;
      out->push_back(r);
    }
  };
  gather(c.targets, &ev.targets);
  if (with_checks) gather(c.checks, &ev.checks);
  for (const TargetResult& r : ev.targets) {
    // A run that faulted, or gave no error at all, is as far as it gets.
    const double ratio = r.completed && r.sim > 0 && std::isfinite(r.sim) ? r.sim / r.target.value : 1e-6;
    ev.objective += r.target.weight * std::pow(std::log(ratio), 2);
  }
  return ev;
}

// The largest |ln| of a target's ratio between two evaluations of the same
// targets (capped at 100; 100 where one side is 0 and the other not).
double LargestChange(const std::vector<TargetResult>& a, const std::vector<TargetResult>& b) {
  double largest = 0;
  for (std::size_t j = 0; j < a.size() && j < b.size(); ++j) {
    const double x = a[j].sim, y = b[j].sim;
    if (x == y) continue;
    largest = std::max(largest, x > 0 && y > 0 ? std::min(std::abs(std::log(y / x)), 100.0) : 100.0);
  }
  return largest;
}

// BoundEffects with the targets at `values` already run.
std::vector<double> ProbeBounds(const Calibration& c, const std::vector<FitParameter>& params,
                                const std::vector<double>& values, const std::vector<std::string>& at_bound,
                                const std::vector<TargetResult>& at_values, int jobs, RobotCache* robots,
                                const std::atomic<bool>* stop) {
  std::vector<double> out(values.size(), -1.0);
  for (std::size_t i = 0; i < values.size() && i < at_bound.size(); ++i) {
    if (at_bound[i].empty() || (stop && stop->load())) continue;
    const CalibrationKnob& k = c.knobs[static_cast<std::size_t>(params[i].knob)];
    std::vector<double> x = values;
    const double step = 0.1 * (k.hi - k.lo);
    const double inward = at_bound[i] == "min" ? 1 : -1;
    x[i] = Applied(k, values[i] + inward * step);
    if (x[i] == values[i]) x[i] = values[i] + inward;  // an integer knob's range under 5: one whole step
    out[i] = LargestChange(at_values, Evaluate(c, params, x, false, jobs, robots, stop).targets);
  }
  return out;
}

// The fit file (tools/scenario/fit_file.h) of a result.
FitFile FitOf(const Calibration& c, const CalibrationResult& res, const std::string& command) {
  FitFile fit;
  fit.calibration = fs::path(c.file).filename().string();
  fit.seeds = c.seeds;
  fit.command = command;
  fit.objective = res.objective;
  fit.evaluations = res.evaluations;
  for (const CalibrationFixed& f : c.fixed) SetValue(fit.shared, f.key, f.value);
  for (std::size_t i = 0; i < res.parameters.size(); ++i) {
    const FitParameter& p = res.parameters[i];
    const CalibrationKnob& k = c.knobs[static_cast<std::size_t>(p.knob)];
    if (p.experiment.empty()) {
      SetValue(fit.shared, k.key, res.values[i]);
    } else {
      if (!fit.experiments[p.experiment]) fit.experiments[p.experiment] = YAML::Node(YAML::NodeType::Map);
      SetValue(fit.experiments[p.experiment], k.key, res.values[i]);
    }
    fit.parameters.push_back({k.key, p.experiment, res.values[i], k.lo, k.hi,
                              res.at_bound[i].empty() ? std::string("no") : res.at_bound[i],
                              i < res.bound_effect.size() ? res.bound_effect[i] : -1.0});
  }
  // An experiment with shared values only, or checks only, has no values of
  // its own, but is named: its scenarios read the fit through it.
  for (const TargetResult& t : res.targets)
    if (!fit.experiments[t.target.experiment]) fit.experiments[t.target.experiment] = YAML::Node(YAML::NodeType::Map);
  for (const TargetResult& t : res.checks)
    if (!fit.experiments[t.target.experiment]) fit.experiments[t.target.experiment] = YAML::Node(YAML::NodeType::Map);
  const auto rows = [](const std::vector<TargetResult>& list) {
    std::vector<FitFile::Row> out;
    for (const TargetResult& r : list)
      out.push_back({r.target.experiment, fs::path(r.target.scenario).filename().string(), r.target.name,
                     r.target.metric, r.target.value, r.sim, r.sim_std, r.sim / r.target.value, r.completed});
    return out;
  };
  fit.residuals = rows(res.targets);
  fit.checks = rows(res.checks);
  for (const SensitivityCell& sc : res.sensitivity)
    fit.sensitivity.push_back({sc.key, sc.cell.experiment, sc.cell.name, sc.cell.metric, sc.value, sc.minus, sc.plus,
                               sc.cell_minus, sc.cell_plus, sc.elasticity, sc.how});
  for (const ChosenValue& v : c.chosen) fit.chosen.push_back({v.key, v.rows, v.value, v.among, v.basis});
  return fit;
}

}  // namespace

CalibrationResult RunCalibration(const Calibration& c, int jobs, const std::string& out_dir, bool write_output,
                                 const std::string& command, std::ostream& log, const std::atomic<bool>* stop) {
  const std::vector<FitParameter> params = Parameters(c);
  const std::size_t n = params.size();
  std::vector<Evaluation> history;
  RobotCache robots;
  // The optimiser works on the unit box: u in [0, 1] per parameter.
  const auto to_x = [&](const std::vector<double>& u) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
      const CalibrationKnob& k = c.knobs[static_cast<std::size_t>(params[i].knob)];
      x[i] = Applied(k, k.lo + std::clamp(u[i], 0.0, 1.0) * (k.hi - k.lo));
    }
    return x;
  };
  struct Context {
    std::size_t n;
    std::function<double(const std::vector<double>&)> f;
  } ctx{n, {}};
  ctx.f = [&](const std::vector<double>& u) {
    if (stop && stop->load()) throw nlopt::forced_stop();
    Evaluation ev = Evaluate(c, params, to_x(u), false, jobs, &robots, stop);
    history.push_back(ev);
    log << "  [" << history.size() << "/" << c.max_evaluations << "] objective " << ShortestDecimal(ev.objective);
    for (std::size_t i = 0; i < n; ++i) log << "  " << params[i].Label(c) << "=" << ShortestDecimal(ev.x[i]);
    log << "\n";
    return ev.objective;
  };
  // NLopt's BOBYQA needs two or more dimensions: one knob is fitted by
  // Nelder-Mead whatever the file asks.
  const nlopt::algorithm algo = c.algorithm == "neldermead" || n < 2 ? nlopt::LN_NELDERMEAD : nlopt::LN_BOBYQA;
  nlopt::opt opt(algo, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(c.max_evaluations);
  opt.set_xtol_abs(c.xtol);
  opt.set_initial_step(0.15);
  opt.set_min_objective(
      [](unsigned dim, const double* u, double*, void* data) {
        return static_cast<Context*>(data)->f(std::vector<double>(u, u + dim));
      },
      &ctx);
  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i) {
    const CalibrationKnob& k = c.knobs[static_cast<std::size_t>(params[i].knob)];
    u[i] = (k.start - k.lo) / (k.hi - k.lo);
  }
  CalibrationResult res;
  res.parameters = params;
  if (n == 0) {
    log << "no knobs: the cells at the scenarios' own values\n";
  } else {
    log << "calibrating " << n << " parameter(s) on " << c.targets.size() << " target(s), " << c.seeds.size()
        << " seed(s), " << (algo == nlopt::LN_BOBYQA ? "BOBYQA" : "Nelder-Mead") << ", at most " << c.max_evaluations
        << " evaluations\n";
  }
  double best = 0;
  if (n == 0) {
    history.push_back(Evaluate(c, params, {}, false, jobs, &robots, stop));
    res.stop_reason = "nothing to fit";
  } else try {
    const nlopt::result r = opt.optimize(u, best);
    switch (r) {
      case nlopt::SUCCESS: res.stop_reason = "convergence (NLopt success)"; break;
      case nlopt::MAXEVAL_REACHED: res.stop_reason = "the evaluation budget"; break;
      case nlopt::XTOL_REACHED: res.stop_reason = "the knobs' tolerance"; break;
      case nlopt::FTOL_REACHED: res.stop_reason = "the objective's tolerance"; break;
      default: res.stop_reason = "NLopt result " + std::to_string(static_cast<int>(r)); break;
    }
  } catch (const nlopt::forced_stop&) {
    res.stop_reason = "interrupted";
  } catch (const nlopt::roundoff_limited&) {
    res.stop_reason = "round-off";
  }
  if (stop && stop->load()) {
    res.stop_reason = "interrupted";
    res.evaluations = static_cast<int>(history.size());
    return res;  // nothing written
  }
  if (history.empty()) throw std::runtime_error("the optimiser evaluated nothing");
  // The best point seen (NLopt's own answer is among them), with the checks.
  std::size_t best_i = 0;
  for (std::size_t i = 1; i < history.size(); ++i)
    if (history[i].objective < history[best_i].objective) best_i = i;
  const Evaluation final_ev = Evaluate(c, params, history[best_i].x, true, jobs, &robots, stop);
  res.values = final_ev.x;
  res.objective = final_ev.objective;
  res.evaluations = static_cast<int>(history.size());
  res.targets = final_ev.targets;
  res.checks = final_ev.checks;
  for (std::size_t i = 0; i < n; ++i) res.at_bound.push_back(AtBound(c.knobs[static_cast<std::size_t>(params[i].knob)], res.values[i]));
  res.bound_effect = ProbeBounds(c, params, res.values, res.at_bound, final_ev.targets, jobs, &robots, stop);
  if (stop && stop->load()) {
    res.stop_reason = "interrupted";
    return res;  // nothing written
  }
  if (!c.sensitivity.empty()) {
    res.sensitivity = MeasureSensitivity(
        c, [&](const std::string& experiment, std::uint64_t seed) { return PointSets(c, params, res.values, experiment, seed); },
        jobs, stop, log);
    if (stop && stop->load()) {
      res.stop_reason = "interrupted";
      return res;  // nothing written
    }
  }

  fs::create_directories(out_dir);
  {
    std::ostringstream csv;
    csv << "evaluation";
    for (const FitParameter& p : params) csv << "," << CsvField(p.Label(c));
    csv << ",objective";
    for (const TargetResult& t : final_ev.targets)
      csv << "," << CsvField(t.target.experiment + "." + t.target.name + "." + t.target.metric);
    csv << "\n";
    for (std::size_t i = 0; i < history.size(); ++i) {
      csv << i + 1;
      for (double x : history[i].x) csv << "," << ShortestDecimal(x);
      csv << "," << ShortestDecimal(history[i].objective);
      for (const TargetResult& t : history[i].targets) csv << "," << ShortestDecimal(t.sim);
      csv << "\n";
    }
    WriteTextFile(out_dir + "/evaluations.csv", csv.str());
  }
  WriteFit(out_dir + "/fit.yaml", FitOf(c, res, command));
  if (!res.sensitivity.empty()) WriteSensitivityCsv(out_dir + "/sensitivity.csv", res.sensitivity);
  if (write_output) {
    if (c.output.empty()) throw InputError(c.file + ": --write needs `output:` in the calibration file");
    WriteFit(c.output, FitOf(c, res, command));
    log << "wrote " << c.output << "\n";
  }
  log << "fit after " << res.evaluations << " evaluations (stopped by " << res.stop_reason << "), objective "
      << ShortestDecimal(res.objective) << "\n";
  for (std::size_t i = 0; i < n; ++i)
    log << "  " << params[i].Label(c) << " = " << ShortestDecimal(res.values[i])
        << (res.at_bound[i].empty() ? ""
            : UnidentifiedAtBound(res.bound_effect[i])
                ? "  AT ITS BOUND (" + res.at_bound[i] + "), unidentified: a tenth of its range inward moves no " +
                      "target by 1 % (" + Fixed(100 * res.bound_effect[i], 2) + " %): these rows do not fix it"
                : "  AT ITS BOUND (" + res.at_bound[i] + "): the model cannot reach these rows inside its range (" +
                      "a tenth of its range inward moves a target by " + Fixed(100 * res.bound_effect[i], 1) + " %)")
        << "\n";
  const auto table = [&](const char* title, const std::vector<TargetResult>& list) {
    if (list.empty()) return;
    log << title << "\n";
    for (const TargetResult& t : list) {
      log << "  " << LeftAligned(t.target.experiment, 14) << " " << LeftAligned(t.target.name, 10) << " "
          << LeftAligned(t.target.metric, 13) << " target " << RightAligned(Fixed(t.target.value, 4), 9) << "  sim "
          << RightAligned(Fixed(t.sim, 4), 9) << " +- " << Fixed(t.sim_std, 4) << "  ("
          << Fixed(t.sim / t.target.value, 2) << "x)" << (t.completed ? "" : "  NOT COMPLETED") << "\n";
    }
  };
  table("targets:", res.targets);
  table("checks (not fitted):", res.checks);

  // The objective against the evaluation, and the best so far.
  // Any of the fit's models serves the renderer (plots draw no scene).
  OffscreenRenderer r(robots.models.begin()->second->m(), 1000, 560, RenderLook{false, false, 0, 150});
  Series all, best_so_far;
  all.name = "objective";
  best_so_far.name = "best so far";
  std::copy(PlotColour(0), PlotColour(0) + 3, all.rgb);
  std::copy(PlotColour(1), PlotColour(1) + 3, best_so_far.rgb);
  best_so_far.style = PlotStyle(1);
  double b = INFINITY;
  for (std::size_t i = 0; i < history.size(); ++i) {
    b = std::min(b, history[i].objective);
    all.x.push_back(static_cast<double>(i + 1));
    all.y.push_back(std::log10(std::max(history[i].objective, 1e-12)));
    best_so_far.x.push_back(static_cast<double>(i + 1));
    best_so_far.y.push_back(std::log10(std::max(b, 1e-12)));
  }
  Panel p{fs::path(c.file).filename().string() + ": sum of w ln(sim/target)^2", "evaluation", "log10 objective",
          {all, best_so_far}};
  WritePng(out_dir + "/objective.png", r.width(), r.height(), DrawPlot(&r, "vfsim calibrate", {p}));
  if (!res.sensitivity.empty()) {
    DrawSensitivityMap(out_dir + "/sensitivity.png", fs::path(c.file).filename().string() + ": sensitivity of each cell",
                       res.sensitivity, *robots.models.begin()->second);
  }
  return res;
}

std::vector<double> BoundEffects(const Calibration& c, const std::vector<double>& values,
                                 const std::vector<std::string>& at_bound, int jobs,
                                 const std::atomic<bool>* stop) {
  const std::vector<FitParameter> params = Parameters(c);
  if (values.size() != params.size() || at_bound.size() != params.size())
    throw std::invalid_argument("BoundEffects: one value and one at_bound per fitted parameter");
  RobotCache robots;
  const Evaluation base = Evaluate(c, params, values, false, jobs, &robots, stop);
  return ProbeBounds(c, params, values, at_bound, base.targets, jobs, &robots, stop);
}

}  // namespace vfsim
