// The paper's figures: the runs' data into sim/'s plots (mjr_figure, so the
// figures need nothing that the renders do not already need) and, for
// Fig. 10, its 3-D path plot.
#include "controller/units.h"
#include "tools/scenario/paper_values.h"
#include "tools/paper/paper_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <tuple>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>

#include "controller/number_format.h"
#include "sim/kinematics.h"
#include "sim/render/path_plot.h"
#include "sim/render/plot.h"
#include "tools/scenario/build_info.h"
#include "tools/experiment/experiment.h"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLaws[] = {"none", "manual", "autonomous"};

// The first seed's ticks.csv of a row: results/<experiment>/<law>/seed=N/.
std::string FirstRun(const std::string& dir, const std::string& prefix = "seed=") {
  std::vector<std::string> runs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && e.path().filename().string().rfind(prefix, 0) == 0) runs.push_back(e.path().string());
  if (runs.empty()) throw std::runtime_error(dir + ": no run " + prefix + "* (run `vfsim reproduce` first)");
  std::sort(runs.begin(), runs.end());
  return runs.front() + "/ticks.csv";
}

Series Make(const std::string& name, const std::vector<double>& x, const std::vector<double>& y, int colour,
            double scale = 1, const std::vector<double>* minus = nullptr) {
  Series s;
  s.name = name;
  s.x = x;
  s.y.resize(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) s.y[i] = scale * (y[i] - (minus ? (*minus)[i] : 0));
  std::copy(PlotColour(colour), PlotColour(colour) + 3, s.rgb);
  s.style = PlotStyle(colour);
  return s;
}

// Fig. 10: the tool tip's path about the pivot in 3-D, mm from the pivot,
// one colour per law, inside a labelled box (sim/render/path_plot.h).
void PivotPath(OffscreenRenderer* r, const mjData* d, const std::vector<std::map<std::string, std::vector<double>>>& runs,
               const std::string& path) {
  PathPlot plot;
  plot.caption = "Fig. 10  Tool-tip path about the pivot, mm from the pivot point (seed 1)";
  for (const auto& t : runs) {
    std::vector<Vec3> p;
    const std::size_t n = t.at("t").size(), step = std::max<std::size_t>(1, n / 1500);
    for (std::size_t i = 0; i < n; i += step) {
      const Vec3 v(t.at("p_tcp_x")[i] - t.at("p_tar_x")[i], t.at("p_tcp_y")[i] - t.at("p_tar_y")[i],
                   t.at("p_tcp_z")[i] - t.at("p_tar_z")[i]);
      p.push_back(1e3 * v);  // mm
    }
    plot.paths.push_back(p);
  }
  plot.legend.assign(std::begin(kLaws), std::end(kLaws));
  WritePng(path, r->width(), r->height(), DrawPathPlot(r, d, plot));
}


// Figs. 5-8 and 11 (line plots) and 10 (the 3-D path), from the first seed's
// ticks of each row, into fig_dir.
void PlotFigures(const std::string& results_dir, const std::string& fig_dir, std::ostream& log, FigureFiles* files) {
  const Scenario pivot = LoadScenario(SourceDir() + "/scenarios/paper/pivot.yaml", "autonomous", {});
  const auto robot = LoadRobot(pivot);
  DataPtr d = robot->MakeData();
  ComputeState(*robot, d.get());
  OffscreenRenderer r(robot->m(), 1400, 860, RenderLook{false, false, 0, 150});
  const auto figure = [&](const std::string& file, const std::string& caption, const std::vector<Panel>& panels) {
    WritePng(fig_dir + "/" + file, r.width(), r.height(), DrawPlot(&r, caption, panels));
    files->figures.emplace_back(caption, "figures/" + file);
    log << "  figures/" << file << "\n";
  };

  // Fig. 5: the k_d sweep, as written and under our reading (issue 33: the
  // written projection's kicks at each reversal against the banded one's).
  for (const auto& [sweep, file, caption] :
       {std::tuple<std::string, std::string, std::string>{"kd_sweep", "fig5_kd_sweep.png",
                                                          "Fig. 5  Position error vs time for each k_d"},
        {"readings/ours/kd_sweep", "fig5_kd_sweep_ours.png",
         "Fig. 5, our reading  Position error vs time for each k_d"}}) {
    if (!fs::exists(results_dir + "/" + sweep)) continue;
    Panel p{"Manual compensation from 6 mm off the line, first seed", "time (s)", "position error |e_Vp| (mm)", {}};
    p.from_zero = true;
    int i = 0;
    for (const std::string& v : ReadPaperValues(PaperValuesPath()).kd_values) {
      const auto t = ReadTicks(FirstRun(results_dir + "/" + sweep, "control.k_d=" + v + "__"));
      p.series.push_back(Make("k_d = " + v, t.at("t"), t.at("err_pos_mm"), i++));
    }
    figure(file, caption, {p});
  }

  // Figs. 6-8: the translational fixture.
  std::map<std::string, std::map<std::string, std::vector<double>>> tr, pv;
  for (const char* law : kLaws) {
    tr[law] = ReadTicks(FirstRun(results_dir + "/translational/" + law));
    pv[law] = ReadTicks(FirstRun(results_dir + "/pivot/" + law));
  }
  {
    std::vector<Panel> panels{{"along x (off the line)", "", "x - x_tar (mm)", {}},
                              {"along y (the allowed line)", "", "y - y_tar (mm)", {}},
                              {"along z (off the line)", "time (s)", "z - z_tar (mm)", {}}};
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
      for (int l = 0; l < 3; ++l) {
        const auto& t = tr[kLaws[l]];
        panels[a].series.push_back(Make(kLaws[l], t.at("t"), t.at(std::string("p_tcp_") + axes[a]), l, 1e3,
                                        &t.at(std::string("p_tar_") + axes[a])));
      }
    figure("fig6_translational_position.png", "Fig. 6  TCP position vs time, translational VF along y", panels);
  }
  {
    std::vector<Panel> panels{{"about x (tool frame)", "", "e_Vr,x (deg)", {}},
                              {"about y (tool frame)", "", "e_Vr,y (deg)", {}},
                              {"about z (tool frame)", "time (s)", "e_Vr,z (deg)", {}}};
    const char* axes[3] = {"ev_rx", "ev_ry", "ev_rz"};
    for (int a = 0; a < 3; ++a)
      for (int l = 0; l < 3; ++l)
        panels[a].series.push_back(Make(kLaws[l], tr[kLaws[l]].at("t"), tr[kLaws[l]].at(axes[a]), l, kDegPerRad));
    figure("fig7_translational_orientation.png",
           "Fig. 7  TCP orientation error vs time, translational VF", panels);
  }
  // |e_Vp| and |e_Vr| of the laws from `first` on (Figs. 8 and 11).
  const auto error_figure = [&](const auto& runs, int first, const char* file, const char* title) {
    std::vector<Panel> panels{{"position", "", "|e_Vp| (mm)", {}}, {"orientation", "time (s)", "|e_Vr| (deg)", {}}};
    for (Panel& p : panels) p.from_zero = true;
    for (int l = first; l < 3; ++l) {
      panels[0].series.push_back(Make(kLaws[l], runs.at(kLaws[l]).at("t"), runs.at(kLaws[l]).at("err_pos_mm"), l));
      panels[1].series.push_back(Make(kLaws[l], runs.at(kLaws[l]).at("t"), runs.at(kLaws[l]).at("err_ori_deg"), l));
    }
    figure(file, title, panels);
  };
  error_figure(tr, 1, "fig8_translational_error.png", "Fig. 8  Deviation error, manual vs autonomous compensation");
  error_figure(pv, 0, "fig11_pivot_error.png", "Fig. 11  Deviation error during the 360 deg pivot");
  PivotPath(&r, d.get(), {pv["none"], pv["manual"], pv["autonomous"]}, fig_dir + "/fig10_pivot_path.png");
  files->figures.emplace_back("Fig. 10  Tool-tip path about the pivot (3-D)", "figures/fig10_pivot_path.png");
  log << "  figures/fig10_pivot_path.png\n";
}

// Renders of the set-up (Figs. 1, 4, 9) and a video per experiment, rerun
// from the scenarios (same seed, so the same motion as the tables' first run).
struct Shot {
  std::string file, scenario, name, camera, caption;
  double at_s;  // < 0: a video of the whole run
};

// In REPORT.md's order; rendered longest first (the pivot's 51 s video).
const std::vector<Shot>& Shots() {
  static const std::vector<Shot> shots{
      {"fig1_setup.png", "translational", "autonomous", "overview", "Fig. 1  The set-up: PA10-6C, Mini45, handle", 2},
      {"fig4_translational.png", "translational", "autonomous", "translational",
       "Fig. 4  The translational VF: the allowed line along y", 5},
      {"fig9_pivot.png", "pivot", "autonomous", "pivot", "Fig. 9  The pivot: pointer, pivot point, rotation axis", 6},
      {"translational_autonomous.mp4", "translational", "autonomous", "translational",
       "Translational VF, autonomous compensation", -1},
      {"pivot_autonomous.mp4", "pivot", "autonomous", "pivot", "Pivot, autonomous compensation", -1},
      {"kd_sweep_kd0.9.mp4", "kd_sweep", "", "translational", "k_d sweep, k_d = 0.9: manual compensation from 6 mm",
       -1},
  };
  return shots;
}
constexpr int kRenderOrder[] = {4, 5, 3, 0, 1, 2};

// Runs a program (args[0], the rest its arguments) with stdout discarded and
// stderr to `log`; its exit status, or 128 + the signal that ended it, or
// -1 if it could not start.
int RunProgram(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (err != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

}  // namespace

PaperFigures::PaperFigures(const std::string& results_dir, int jobs, const std::atomic<bool>* stop)
    : results_dir_(results_dir),
      fig_tmp_(results_dir + "/figures.part"),
      vid_tmp_(results_dir + "/videos.part"),
      stop_(stop),
      errors_(Shots().size()) {
  // Everything goes to fresh folders beside the final ones, renamed at the end:
  // a machine that cannot render leaves the old figures as they were.
  fs::remove_all(fig_tmp_);
  fs::remove_all(vid_tmp_);
  fs::create_directories(fig_tmp_);
  fs::create_directories(vid_tmp_);
  const int workers = std::max(1, std::min(jobs, static_cast<int>(Shots().size())));
  for (int w = 0; w < workers; ++w)
    workers_.emplace_back([this] {
      for (;;) {
        const std::size_t k = next_.fetch_add(1);
        if (k >= std::size(kRenderOrder)) return;
        Render(static_cast<std::size_t>(kRenderOrder[k]));
      }
    });
}

// Each shot is `vfsim render` in a process of its own: llvmpipe crashed, one
// reproduction in a few, with two threads of one process drawing at once
// (inside mjr_render, the other thread waiting on a Mesa lock). A process
// is what the renderer is tested as, and its frames are the same.
void PaperFigures::Render(std::size_t i) {
  const Shot& shot = Shots()[i];
  if (stop_ && stop_->load()) {
    errors_[i] = "interrupted";
    return;
  }
  const bool video = shot.at_s < 0;
  std::vector<std::string> args{"/proc/self/exe", "render", SourceDir() + "/scenarios/paper/" + shot.scenario + ".yaml"};
  if (!shot.name.empty()) args.insert(args.end(), {"--name", shot.name});
  args.insert(args.end(), {"--camera", shot.camera, "--title", shot.caption,
                           // Shadowed: a 720p video with them renders faster
                           // than real time here (tests/bench/render_bench.cc).
                           "--shadows"});
  if (video)
    args.insert(args.end(), {"--video", vid_tmp_ + "/" + shot.file, "--size", "854x480"});  // small files
  else
    args.insert(args.end(), {"--still", fig_tmp_ + "/" + shot.file, "--at", ShortestDecimal(shot.at_s)});
  const std::string log = fig_tmp_ + "/" + shot.file + ".log";
  const int status = RunProgram(args, log);
  if (status != 0) {
    std::ifstream in(log);
    std::stringstream why;
    why << in.rdbuf();
    errors_[i] = shot.file + ": vfsim render exited with " + std::to_string(status) + ": " + why.str();
  }
  std::error_code ec;
  fs::remove(log, ec);
}

void PaperFigures::Join() {
  for (std::thread& t : workers_)
    if (t.joinable()) t.join();
}

PaperFigures::~PaperFigures() {
  next_ = std::size(kRenderOrder);  // no new shot starts; the running ones end with the stop flag or their run
  Join();
  std::error_code ec;
  fs::remove_all(fig_tmp_, ec);
  fs::remove_all(vid_tmp_, ec);
}

FigureFiles PaperFigures::Finish(std::ostream& log) {
  FigureFiles files;
  log << "figures\n";
  PlotFigures(results_dir_, fig_tmp_, log, &files);
  Join();
  for (std::size_t i = 0; i < Shots().size(); ++i) {
    const Shot& shot = Shots()[i];
    if (!errors_[i].empty()) throw RenderError(errors_[i]);
    const bool video = shot.at_s < 0;
    (video ? files.videos : files.figures).emplace_back(shot.caption, (video ? "videos/" : "figures/") + shot.file);
    log << "  " << (video ? "videos/" : "figures/") << shot.file << "\n";
  }
  for (const auto& [tmp, final_dir] :
       {std::pair{fig_tmp_, results_dir_ + "/figures"}, std::pair{vid_tmp_, results_dir_ + "/videos"}}) {
    fs::remove_all(final_dir);
    fs::rename(tmp, final_dir);
  }
  return files;
}

}  // namespace vfsim
