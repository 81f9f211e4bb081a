// `vfsim plot`: folders to series, series to panels, panels to a PNG.
#include "tools/experiment/run_plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "controller/units.h"
#include "sim/render/plot.h"
#include "sim/robot_model.h"
#include "tools/experiment/run_output.h"
#include "tools/scenario/scenario.h"
#include "tools/experiment/sweep.h"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

using Ticks = std::map<std::string, std::vector<double>>;

// One line of the plot (a run), or one band (a sweep point over its seeds).
struct Source {
  std::string name;
  std::vector<Ticks> runs;  // one, or the seeds of a sweep point
};

// A kind: its panels, and the quantity each shows from a run's ticks.
struct Quantity {
  std::string title, ylabel;
  std::vector<double> (*of)(const Ticks&);
  bool magnitude = false;  // never negative: its axis starts at 0
};

std::vector<double> Column(const Ticks& t, const std::string& c) { return t.at(c); }
std::vector<double> Offset(const Ticks& t, char axis) {
  std::vector<double> v = t.at(std::string("p_tcp_") + axis);
  const std::vector<double>& tar = t.at(std::string("p_tar_") + axis);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1e3 * (v[i] - tar[i]);
  return v;
}
std::vector<double> Degrees(const Ticks& t, const std::string& c) {
  std::vector<double> v = t.at(c);
  for (double& x : v) x *= kDegPerRad;
  return v;
}
std::vector<double> Norm(const Ticks& t, const std::string& prefix) {
  const std::vector<double>&x = t.at(prefix + "x"), &y = t.at(prefix + "y"), &z = t.at(prefix + "z");
  std::vector<double> v(x.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
  return v;
}

const std::map<std::string, std::vector<Quantity>>& Kinds() {
  static const std::map<std::string, std::vector<Quantity>> kinds{
      {"position",
       {{"along x", "x - x_tar (mm)", [](const Ticks& t) { return Offset(t, 'x'); }},
        {"along y", "y - y_tar (mm)", [](const Ticks& t) { return Offset(t, 'y'); }},
        {"along z", "z - z_tar (mm)", [](const Ticks& t) { return Offset(t, 'z'); }}}},
      {"orientation",
       {{"about x (tool frame)", "e_Vr,x (deg)", [](const Ticks& t) { return Degrees(t, "ev_rx"); }},
        {"about y (tool frame)", "e_Vr,y (deg)", [](const Ticks& t) { return Degrees(t, "ev_ry"); }},
        {"about z (tool frame)", "e_Vr,z (deg)", [](const Ticks& t) { return Degrees(t, "ev_rz"); }}}},
      {"error",
       {{"position", "|e_Vp| (mm)", [](const Ticks& t) { return Column(t, "err_pos_mm"); }, true},
        {"orientation", "|e_Vr| (deg)", [](const Ticks& t) { return Column(t, "err_ori_deg"); }, true}}},
      {"force",
       {{"the hand's force on the handle", "|f| (N)", [](const Ticks& t) { return Norm(t, "hand_f"); }, true},
        {"the hand's torque on the handle", "|tau| (N m)", [](const Ticks& t) { return Norm(t, "hand_t"); }, true}}},
      {"mode",
       {{"the law at each tick: 0 none, 1 manual, 2 autonomous", "mode",
         [](const Ticks& t) { return Column(t, "mode"); }}}},
  };
  return kinds;
}

Ticks ReadRun(const fs::path& dir) {
  const std::string file = FindTicks(dir.string());
  if (file.empty())
    throw InputError(dir.string() + ": no ticks.csv or ticks.npy (allowed: a run folder recorded with record.ticks: "
                     "true, or a sweep folder)");
  Ticks t = ReadTicks(file);
  if (t["t"].empty()) throw InputError(file + ": no ticks (allowed: a run that ran at least one tick)");
  return t;
}

// A folder's name in the legend: its own, with its parent's when its own
// says little (seed=1 of results/pivot/manual/seed=1 is manual/seed=1).
std::string Label(const fs::path& dir) {
  const fs::path clean = dir.lexically_normal();
  const fs::path p = clean.filename().empty() ? clean.parent_path() : clean;
  const std::string own = p.filename().string();
  if (own.rfind("seed=", 0) == 0 && !p.parent_path().filename().empty())
    return p.parent_path().filename().string() + "/" + own;
  return own.empty() ? dir.string() : own;
}

std::vector<Source> ReadSources(const std::vector<std::string>& dirs) {
  // The flags of the runs a line stands for (RunFlags), from their summaries:
  // " [law error mismatch: 2 of 3 runs]", "" for clean ones.
  const auto flag_note = [](const std::vector<fs::path>& runs) {
    std::vector<int> flagged(RunFlags().size(), 0);
    for (const fs::path& run : runs) {
      if (!fs::exists(run / "summary.json")) continue;
      SummaryDigest d;
      try {
        d = ReadSummary((run / "summary.json").string());
      } catch (const InputError&) {
        continue;  // an older vfsim's summary, without flags: the line is drawn, unflagged
      }
      for (std::size_t i = 0; i < flagged.size(); ++i) flagged[i] += d.flags[i] != 0;
    }
    std::string note;
    for (std::size_t i = 0; i < flagged.size(); ++i)
      if (flagged[i])
        note += (note.empty() ? " [" : ", ") + std::string(RunFlags()[i].words) +
                (runs.size() > 1 ? ": " + std::to_string(flagged[i]) + " of " + std::to_string(runs.size()) : "");
    return note.empty() ? note : note + "]";
  };
  std::vector<Source> sources;
  for (const std::string& d : dirs) {
    const fs::path dir(d);
    if (!fs::is_directory(dir)) throw InputError(d + ": no such folder (allowed: run or sweep folders)");
    const fs::path manifest = dir / "sweep.json";
    if (!fs::exists(manifest)) {
      sources.push_back({Label(dir) + flag_note({dir}), {ReadRun(dir)}});
      continue;
    }
    // The points in order, grouped by their values: one band each.
    std::vector<std::string> columns;
    const std::vector<SweepPoint> points = ReadSweepPoints(d, &columns);
    std::vector<std::vector<std::string>> order;
    std::map<std::vector<std::string>, Source> groups;
    std::map<std::vector<std::string>, std::vector<fs::path>> folders;
    for (const SweepPoint& p : points) {
      const std::vector<std::string>& values = p.values;
      const fs::path run = dir / p.dir_name;
      if (FindTicks(run.string()).empty()) continue;  // another shard's, or not run
      if (!groups.count(values)) {
        std::string name;
        for (std::size_t c = 0; c < columns.size() && c < values.size(); ++c)
          name += (name.empty() ? "" : ", ") + columns[c] + " = " + values[c];
        groups[values].name = name.empty() ? Label(dir) : name;
        order.push_back(values);
      }
      groups[values].runs.push_back(ReadRun(run));
      folders[values].push_back(run);
    }
    if (order.empty()) throw InputError(d + ": a sweep with no recorded run (allowed: a sweep that ran)");
    for (const auto& key : order) {
      Source& s = groups[key];
      s.name += " (" + std::to_string(s.runs.size()) + (s.runs.size() == 1 ? " run)" : " seeds, mean +- std)") +
                flag_note(folders[key]);
      sources.push_back(std::move(s));
    }
  }
  return sources;
}

// A source's series for one quantity: the run's line, or the seeds' mean
// with a band of +- one standard deviation (over the ticks all seeds have).
Series Make(const Source& src, const Quantity& q, int index) {
  Series s;
  s.name = src.name;
  std::copy(PlotColour(index), PlotColour(index) + 3, s.rgb);
  s.style = PlotStyle(index);
  std::vector<std::vector<double>> ys;
  std::size_t n = SIZE_MAX;
  for (const Ticks& t : src.runs) {
    ys.push_back(q.of(t));
    n = std::min(n, ys.back().size());
  }
  s.x.assign(src.runs.front().at("t").begin(), src.runs.front().at("t").begin() + static_cast<long>(n));
  s.y.assign(n, 0);
  for (const auto& y : ys)
    for (std::size_t i = 0; i < n; ++i) s.y[i] += y[i] / static_cast<double>(ys.size());
  if (ys.size() > 1) {
    s.lo.resize(n), s.hi.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      double var = 0;
      for (const auto& y : ys) var += (y[i] - s.y[i]) * (y[i] - s.y[i]);
      const double sd = std::sqrt(var / static_cast<double>(ys.size() - 1));
      s.lo[i] = s.y[i] - sd, s.hi[i] = s.y[i] + sd;
    }
  }
  return s;
}

}  // namespace

const std::vector<std::string>& PlotKinds() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, q] : Kinds()) n.push_back(name);
    return n;
  }();
  return names;
}

int PlotRuns(const PlotRequest& req) {
  const auto kind = Kinds().find(req.kind);
  if (kind == Kinds().end()) {
    std::string allowed;
    for (const std::string& k : PlotKinds()) allowed += (allowed.empty() ? "" : ", ") + k;
    throw InputError("--kind " + req.kind + " (allowed: " + allowed + ")");
  }
  if (req.out_png.size() < 5 || req.out_png.compare(req.out_png.size() - 4, 4, ".png") != 0)
    throw InputError("-o " + req.out_png + ": not a .png file name (allowed: *.png)");
  const fs::path parent = fs::path(req.out_png).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw InputError("-o " + req.out_png + ": no such folder " + parent.string());
  const std::vector<Source> sources = ReadSources(req.dirs);
  if (sources.size() > 8)
    throw InputError(std::to_string(sources.size()) + " runs and sweep points to plot (allowed: at most 8, one colour each)");
  std::vector<Panel> panels;
  for (const Quantity& q : kind->second) {
    Panel p{q.title, "", q.ylabel, {}};
    p.from_zero = q.magnitude;
    for (std::size_t i = 0; i < sources.size(); ++i) p.series.push_back(Make(sources[i], q, static_cast<int>(i)));
    panels.push_back(p);
  }
  panels.back().xlabel = "time (s)";
  // The renderer's context needs a model; any does, as plots draw no scene.
  const RobotModel model(ModelsDir() + "/pa10.xml");
  OffscreenRenderer r(model.m(), req.width, req.height, RenderLook{false, false, 0, 150});
  const std::string title = req.title.empty() ? "vfsim plot: " + req.kind : req.title;
  WritePng(req.out_png, r.width(), r.height(), DrawPlot(&r, title, panels));
  return static_cast<int>(sources.size());
}

}  // namespace vfsim
