// vfsim's command line: run one scenario, sweep many, or reproduce the
// paper's experiments. Exit codes: 0 success, 2 bad input, 3 a fault or an
// interruption, 1 cannot render or internal error.
#include "tools/vfsim/cli.h"

#include <algorithm>
#include <CLI/CLI.hpp>

#include <sched.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <iostream>
#include <optional>
#include <thread>

#include "tools/scenario/build_info.h"
#include "tools/scenario/law_plugins.h"
#include "tools/experiment/calibration.h"
#include "tools/experiment/file_formats.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/study.h"
#include "tools/experiment/sweep.h"
#include "tools/live/live.h"
#include "tools/experiment/tick_columns.h"
#include "tools/paper/paper_report.h"
#include "tools/paper/paper_runs.h"
#include "tools/experiment/run_plot.h"
#include "tools/scenario/scenario_schema.h"
#include "tools/scenario/text_file.h"

namespace {

// Ctrl-C asks the running loops to stop at their next tick; they leave every
// complete row and a summary saying they were interrupted. A signal handler
// can only reach a flag with static storage: this one, and nothing else.
std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

constexpr int kOk = 0, kInternal = 1, kBadInput = 2, kFault = 3;

int ExitFor(vfsim::RunStatus status) {
  return status == vfsim::RunStatus::kCompleted ? kOk : kFault;
}

// Everything the command line sets, for every subcommand.
// The cores this process may run on: its affinity mask, which Slurm, taskset
// and containers set (hardware_concurrency counts the whole machine's).
int Cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

struct Options {
  std::string file, name, out_dir, size = "1280x720", plot_size = "1400x860";
  std::vector<std::string> sets, vary_texts, bound_texts, merge_dirs;
  vfsim::RenderRequest render = [] {
    vfsim::RenderRequest r;
    r.frame.camera = vfsim::kWorkspaceCamera;
    r.names = {"--video", "--still", "--at", "--fps", "--size", "--camera", "--look-at", "--distance", "--azimuth",
               "--elevation"};
    return r;
  }();
  int trials = 1, jobs = Cores();
  int reproduce_trials = vfsim::kReportTrials;
  vfsim::Design design;
  std::string shard = "0/1";
  bool resume = false, force = false, allow_missing = false;
  double progress_every_s = 30;
  vfsim::PlotRequest plot;
  std::string reproduce_dir = vfsim::SourceDir() + "/results";
  bool no_figures = false;
  bool posterior = false;  // reproduce: run the prediction bands' study first
  std::string calibration_file, calibration_dir = "calibration";
  bool write_fit = false;
  int calibrate_jobs = Cores();
  bool schema_markdown = false, schema_json = false, schema_ticks = false;
  std::string schema_kind = "scenario";
  bool tty = false;
  std::vector<std::string> plugins;
  std::vector<double> look_at;
  std::optional<double> distance, azimuth, elevation;
  vfsim::LiveOptions live;
  std::string study_file, study_dir;
  std::vector<int> study_sizes;
  int study_repeats = 20;
  double study_alpha = 0.05;
  bool redo_faulted = false, no_plots = false;
};

// The free camera's options, into the request.
void AimCamera(const Options& o, vfsim::RenderRequest* req) {
  if (o.look_at.size() == 3) req->look_at = vfsim::Vec3(o.look_at[0], o.look_at[1], o.look_at[2]);
  req->distance_m = o.distance, req->azimuth_deg = o.azimuth, req->elevation_deg = o.elevation;
}

// --plugin, for every command that reads scenarios: allowed and loaded
// before anything is read, so its laws are choices of control.law.
void AddPluginOption(CLI::App* cmd, Options* o) {
  cmd->add_option("--plugin", o->plugins,
                  "load a law plugin (.so, tools/scenario/law_plugin.h) and allow scenario files to name it in "
                  "control.plugin (repeatable; $VFSIM_PLUGINS: more paths allowed, colon-separated)")
      ->allow_extra_args(false);  // one path each: the scenario may follow
}

// What -o may hold already, as --resume and --force say (run, merge and
// calibrate have no --resume).
vfsim::ExistingOutput Existing(const Options& o) {
  return o.resume ? vfsim::ExistingOutput::kResume : o.force ? vfsim::ExistingOutput::kForce : vfsim::ExistingOutput::kRefuse;
}

// The picture options, shared by `render` and `run --video`.
void AddPictureOptions(CLI::App* cmd, Options* o) {
  cmd->add_option("--size", o->size, "frame size WxH (default 1280x720)");
  cmd->add_option("--fps", o->render.fps, "video frames per second of simulated time (default 30)");
  cmd->add_option("--camera", o->render.frame.camera,
                  "workspace (default: frames the target, the start, the strokes and the boundaries), free (aimed "
                  "with the four options below), or a camera of the model: overview, side, translational, pivot");
  cmd->add_option("--look-at", o->look_at, "a free camera's point looked at, X,Y,Z in m (base frame)")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--distance", o->distance, "a free camera's distance from it, m");
  cmd->add_option("--azimuth", o->azimuth, "a free camera's heading about z, deg (default 138: the overview's)");
  cmd->add_option("--elevation", o->elevation, "a free camera's elevation, deg (negative: from above; default -23)");
  cmd->add_flag("--shadows", o->render.frame.look.shadows, "cast shadows (about 2.5x the time of a frame under software GL; the reproduction's renders have them)");
  cmd->add_flag("--reflections", o->render.frame.look.reflections, "reflect on the floor (about 1.15x the time of a frame)");
  cmd->add_option("--title", o->render.frame.title, "the caption at the frame's foot, after \"vfsim\" (default: the scenario's name)");
}

// What names the scenario, the same for run, render and sweep.
void AddScenarioOptions(CLI::App* cmd, Options* o, const std::string& set_help) {
  // Not CLI::ExistingFile: the loader says what is wrong with the file, in vfsim's words.
  cmd->add_option("scenario", o->file, "scenario YAML file (fields: `vfsim schema --markdown`)")->required();
  cmd->add_option("--name", o->name, "which scenario of a file that holds several");
  cmd->add_option("--set", o->sets, set_help)->allow_extra_args(false);  // one KEY=VALUE each: the scenario may follow
  AddPluginOption(cmd, o);
}

CLI::App* AddRun(CLI::App* app, Options* o) {
  CLI::App* run = app->add_subcommand("run", "Run one scenario");
  AddScenarioOptions(run, o, "override a field: key=value, nested keys with dots (repeatable; a key once, or twice to the same value)");
  run->add_option("-o,--output", o->out_dir, "output folder, new or empty (default: runs/<name>)");
  run->add_flag("--force", o->force, "replace the output folder if vfsim wrote it");
  run->add_option("--video", o->render.video_path, "also render the run to this H.264 .mp4");
  AddPictureOptions(run, o);
  run->footer(
      "Examples:\n"
      "  vfsim run scenarios/paper/translational.yaml --name autonomous -o out/auto\n"
      "  vfsim run scenarios/paper/translational.yaml --name none --set control.c_V=0.1 --set seed=7\n"
      "  vfsim run out/auto/scenario.yaml -o out/again      # repeats a run exactly");
  return run;
}

CLI::App* AddLive(CLI::App* app, Options* o) {
  CLI::App* live = app->add_subcommand("live", "Be the hand: run a scenario in a window, in real time, pushed by you");
  AddScenarioOptions(live, o, "override a field: key=value (repeatable; a key once, or twice to the same value)");
  live->add_option("--device", o->live.device, "mouse (default; Ctrl + drag on the handle), stream (a local socket: tools/live/stream.h), gamepad (SDL2: sticks and triggers, tools/live/gamepad.h) or spacemouse (spacenavd: tools/live/spacemouse.h)");
  live->add_option("--stream", o->live.stream, "the stream's address: udp:PORT (127.0.0.1 only; default udp:47500) or unix:NAME (in $XDG_RUNTIME_DIR)");
  live->add_option("--record", o->live.record_dir, "write the session as a run folder with its input.csv (new or empty)");
  live->add_flag("--force", o->force, "replace the --record folder if vfsim wrote it");
  live->add_option("--duration", o->live.duration_s, "end after this much run time, s (default: at Esc)");
  live->add_option("--size", o->size, "the window's size WxH (default 1280x720)");
  live->add_option("--screenshot", o->live.screenshot, "write the window's last frame to this PNG at the end");
  live->footer(std::string("Keys and mouse:\n") + vfsim::LiveBindings() +
               "\n\nExamples:\n"
               "  vfsim live scenarios/paper/translational.yaml --name autonomous --record out/me\n"
               "  vfsim run out/me/scenario.yaml --set hand.replay.file=input.csv -o out/again   # the same ticks.csv\n"
               "  vfsim live scenarios/paper/translational.yaml --name autonomous --device stream --stream udp:47500");
  return live;
}

CLI::App* AddRender(CLI::App* app, Options* o) {
  CLI::App* render = app->add_subcommand("render", "Render a scenario offscreen: a still or a video (no result folder)");
  AddScenarioOptions(render, o, "override a field: key=value (repeatable; a key once, or twice to the same value)");
  CLI::Option* still = render->add_option("--still", o->render.still_path, "write one PNG frame");
  render->add_option("--at", o->render.still_at_s, "run time of the still, s (default: the end)")
      ->needs(still)
      ->check(CLI::Range(0.0, 36000.0));
  render->add_option("--video", o->render.video_path, "write an H.264 .mp4 of the run (with --still: both, one run)");
  AddPictureOptions(render, o);
  render->footer(
      "Examples:\n"
      "  vfsim render scenarios/paper/pivot.yaml --name autonomous --still pivot.png --at 4 --camera pivot\n"
      "  vfsim render scenarios/paper/translational.yaml --name none --video none.mp4 --size 640x480");
  return render;
}

CLI::App* AddSweep(CLI::App* app, Options* o) {
  CLI::App* sweep = app->add_subcommand("sweep", "Run the product of varied values, several seeds each, in parallel");
  AddScenarioOptions(sweep, o, "override a field for every run: key=value");
  sweep->add_option("--vary", o->vary_texts,
                    "key=v1,v2,... | key=first:step:last | key=linspace(first,last,n); seed=... sets the seeds "
                    "(repeatable; the product is run)");
  sweep->add_option("--sample", o->design.samples, "a random design of N points within --bounds, crossed with --vary")
      ->check(CLI::Range(1, 100000));
  sweep->add_option("--design", o->design.kind, "the random design: lhs (Latin hypercube) or uniform")
      ->check(CLI::IsMember({"lhs", "uniform"}))
      ->capture_default_str();
  sweep->add_option("--bounds", o->bound_texts, "key=low:high, a dimension of the random design (repeatable)");
  sweep->add_option("--design-seed", o->design.seed, "seed of the random design")->capture_default_str();
  sweep->add_option("--trials", o->trials, "seeds per point: seed, seed+1, ...")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  sweep->add_option("-j,--jobs", o->jobs, "parallel runs (default: the cores)")->check(CLI::Range(1, 256))->capture_default_str();
  sweep->add_option("--shard", o->shard, "run share K of N (0 <= K < N) of the points; gather with `vfsim merge`")
      ->capture_default_str();
  sweep->add_option("-o,--output", o->out_dir, "output folder, new or empty")->required();
  sweep->add_option("--progress-every", o->progress_every_s,
                    "off a terminal, a done/total/ETA line this often (s), besides a line per run")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  CLI::Option* resume = sweep->add_flag("--resume", o->resume, "finish the sweep in -o: keep the points that completed");
  sweep->add_flag("--force", o->force, "replace -o if vfsim wrote it")->excludes(resume);
  sweep->footer(
      "Examples:\n"
      "  vfsim sweep scenarios/paper/kd_sweep.yaml --vary control.k_d=0:0.1:0.9 --trials 5 -o out/kd\n"
      "  vfsim sweep scenarios/examples/path.yaml --sample 20 --bounds control.c_U_linear=0.001:0.01 -o out/lhs\n"
      "  vfsim sweep scenarios/paper/kd_sweep.yaml --vary control.k_d=0,0.5 --shard 0/2 -o out/kd.0  # then merge");
  return sweep;
}

CLI::App* AddStudy(CLI::App* app, Options* o) {
  CLI::App* study = app->add_subcommand("study", "A user study of virtual-fixture laws: run it, analyse it, and how many people it needs");
  study->require_subcommand(1);
  CLI::App* run = study->add_subcommand("run", "Run a study's trials (simulated participants: the scripted hand, in parallel; resumable)");
  run->add_option("study", o->study_file, "study YAML file (fields: `vfsim schema --kind study --markdown`)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("-o,--output", o->study_dir, "the study's folder: new, or the same study's to resume it")->required();
  run->add_option("-j,--jobs", o->jobs, "parallel trials (default: the cores)")->check(CLI::Range(1, 256))->capture_default_str();
  run->add_flag("--redo-faulted", o->redo_faulted, "run again the trials that faulted (otherwise kept, as recorded)");
  run->add_option("--device", o->live.device, "real participants: each trial a `vfsim live` session with this device "
                  "(mouse, stream, gamepad, spacemouse)")->capture_default_str();
  run->add_option("--stream", o->live.stream, "real participants, --device stream: its address")->capture_default_str();
  run->add_option("--size", o->size, "real participants: the window's size WxH (default 1280x720)");
  AddPluginOption(run, o);
  CLI::App* analyze = study->add_subcommand("analyze", "The study's table, statistics and plots (statsmodels, scipy)");
  analyze->add_option("dir", o->study_dir, "a folder `vfsim study run` wrote")->required();
  analyze->add_option("--alpha", o->study_alpha, "the tests' level")->check(CLI::Range(0.0001, 0.5))->capture_default_str();
  analyze->add_flag("--no-plots", o->no_plots, "the table and the statistics only");
  CLI::App* power = study->add_subcommand("power", "The share of repeated simulated studies that find each difference, per number of participants");
  power->add_option("study", o->study_file, "study YAML file")->required()->check(CLI::ExistingFile);
  power->add_option("--participants", o->study_sizes, "numbers of participants, e.g. 4,8,12")
      ->required()
      ->delimiter(',')
      ->check(CLI::Range(3, 1000));
  power->add_option("--repeats", o->study_repeats, "simulated studies per number")->check(CLI::Range(1, 10000))->capture_default_str();
  power->add_option("--alpha", o->study_alpha, "the tests' level")->check(CLI::Range(0.0001, 0.5))->capture_default_str();
  power->add_option("-o,--output", o->study_dir, "folder of the repeats and the power table (resumable)")->required();
  power->add_option("-j,--jobs", o->jobs, "parallel trials (default: the cores)")->check(CLI::Range(1, 256))->capture_default_str();
  AddPluginOption(power, o);
  study->footer(
      "Examples:\n"
      "  vfsim study run examples/study/compensation.yaml -o out/study\n"
      "  vfsim study analyze out/study\n"
      "  vfsim study power examples/study/compensation.yaml --participants 4,8,12 --repeats 20 -o out/power");
  return study;
}

// A study of real participants: each trial of the plan, in each
// participant's order, a `vfsim live` session into its folder, one after the
// other. Before each, the trial and the participant's order are printed; on a
// terminal the session waits for Enter (the participant ready). A session ends
// at the task's duration (or Esc); Ctrl-C stops the study, and the trial in
// progress is removed: the same command resumes at it.
int StudyLive(const Options& o, const vfsim::StudyFile& study) {
  namespace fs = std::filesystem;
  const std::vector<vfsim::StudyTrial> plan = vfsim::PrepareStudy(study, o.study_dir);
  std::map<std::string, const vfsim::StudyFile::Task*> tasks;
  for (const vfsim::StudyFile::Task& t : study.tasks) tasks[t.name] = &t;
  std::map<std::string, std::string> orders;  // participant -> its conditions, in order
  for (const vfsim::StudyTrial& t : plan) {
    std::string& order = orders[t.participant];
    if (order.find(t.condition) == std::string::npos) order += (order.empty() ? "" : ", ") + t.condition;
  }
  vfsim::LiveOptions live = o.live;
  vfsim::ParseSize(o.size, "--size", &live.width, &live.height);
  live.interrupt = &g_stop;
  int kept = 0, ran = 0, faults = 0;
  for (std::size_t i = 0; i < plan.size() && !g_stop; ++i) {
    const vfsim::StudyTrial& t = plan[i];
    const fs::path folder = fs::path(o.study_dir) / t.folder;
    bool faulted = false;
    if (vfsim::TrialDone(folder.string(), "", o.redo_faulted, &faulted)) {  // its scenario says how long it lasted
      ++kept;
      faults += faulted;
      continue;
    }
    std::printf("vfsim study: trial %zu of %zu: participant %s (order: %s), block %d, condition %s, task %s, %s %d\n",
                i + 1, plan.size(), t.participant.c_str(), orders[t.participant].c_str(), t.block, t.condition.c_str(),
                t.task.c_str(), t.practice ? "practice" : "trial", t.practice ? -t.trial : t.trial);
    std::fflush(stdout);
    if (o.tty && isatty(fileno(stdin))) {
      std::printf("  press Enter when the participant is ready\n");
      std::string line;
      std::getline(std::cin, line);
    }
    fs::remove_all(folder);
    fs::create_directories(folder.parent_path());
    const vfsim::StudyFile::Task& task = *tasks.at(t.task);
    const vfsim::Scenario s = vfsim::LoadScenario(task.file, task.variant, t.sets);
    live.record_dir = folder.string();
    live.duration_s = s.duration_s;
    (void)vfsim::RunLive(s, live);
    // Ctrl-C during the session: its summary says interrupted, and the trial
    // is lost; one that came as the session ended leaves it finished.
    if (!vfsim::TrialDone(folder.string(), "", o.redo_faulted, &faulted)) {
      fs::remove_all(folder);
      if (g_stop) break;
      ++faults;  // a session that wrote no usable summary
      continue;
    }
    ++ran;
    faults += faulted;
  }
  std::ofstream(fs::path(o.study_dir) / "trials.csv") << vfsim::StudyTable(o.study_dir);
  std::printf("vfsim study %s: %zu trials, %d run, %d kept from before, %d faulted%s\n", study.name.c_str(),
              plan.size(), ran, kept, faults, g_stop ? ", interrupted (run the same command to resume)" : "");
  return g_stop || faults ? kFault : kOk;
}

int Study(const Options& o, CLI::App* study) {
  vfsim::StudyRunOptions options;
  options.jobs = o.jobs;
  options.redo_faulted = o.redo_faulted;
  options.stop = &g_stop;
  if (study->got_subcommand("analyze")) return vfsim::AnalyzeStudy(o.study_dir, o.study_alpha, !o.no_plots) == 0 ? kOk : kInternal;
  const vfsim::StudyFile s = vfsim::ReadStudy(o.study_file);
  if (study->got_subcommand("power")) {
    vfsim::StudyPower(s, o.study_sizes, o.study_repeats, o.study_alpha, options, o.study_dir);
    return g_stop ? kFault : kOk;
  }
  if (!s.ids.empty()) return StudyLive(o, s);
  const vfsim::StudyRunReport r = vfsim::RunStudy(s, options, o.study_dir);
  return r.interrupted || r.faulted ? kFault : kOk;
}

CLI::App* AddMerge(CLI::App* app, Options* o) {
  CLI::App* merge = app->add_subcommand("merge", "Gather the shard folders of one sweep into what one machine writes");
  merge->add_option("shards", o->merge_dirs, "the folders of `vfsim sweep ... --shard K/N`, every K once")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("-o,--output", o->out_dir, "output folder, new or empty")->required();
  merge->add_flag("--force", o->force, "replace -o if vfsim wrote it");
  merge->add_flag("--allow-missing", o->allow_missing,
                  "merge points without a summary.json (an interrupted shard) as not_run rows, exit 3");
  merge->footer("Example:\n  vfsim merge out/kd.0 out/kd.1 -o out/kd");
  return merge;
}

CLI::App* AddPlot(CLI::App* app, Options* o) {
  CLI::App* plot = app->add_subcommand("plot", "Plot runs' ticks: runs overlaid, a sweep as mean ± std over its seeds");
  plot->add_option("runs", o->plot.dirs, "run folders (with ticks.csv) and sweep folders (with sweep.json)")->required();
  plot->add_option("-o,--output", o->plot.out_png, "the figure, a .png")->required();
  plot->add_option("--kind", o->plot.kind, "what to plot")
      ->check(CLI::IsMember(vfsim::PlotKinds()))
      ->capture_default_str();
  plot->add_option("--title", o->plot.title, "the heading (default: vfsim plot: KIND)");
  plot->add_option("--size", o->plot_size, "figure size WxH (the paper's figures' size)")->capture_default_str();
  plot->footer(
      "Kinds: position (TCP - target, mm), orientation (e_Vr, deg), error (|e_Vp|, |e_Vr|), force (the hand's),\n"
      "mode (the law at each tick).\n"
      "Examples:\n"
      "  vfsim plot runs/none runs/autonomous -o cmp.png --kind position\n"
      "  vfsim plot out/kd -o kd.png --kind error        # a sweep: one band per k_d over its seeds");
  return plot;
}

CLI::App* AddReproduce(CLI::App* app, Options* o) {
  CLI::App* reproduce = app->add_subcommand("reproduce", "Reproduce the paper's experiments, tables and report");
  reproduce->add_option("-o,--output", o->reproduce_dir, "output folder (default: the checkout's results/)");
  reproduce->add_option("-j,--jobs", o->jobs, "parallel runs (default: the cores)")->check(CLI::Range(1, 256))->capture_default_str();
  reproduce->add_option("--trials", o->reproduce_trials, "seeds per row (the report needs at least 5)")
      ->check(CLI::Range(vfsim::kReportTrials, 1000))
      ->capture_default_str();
  reproduce->add_flag("--no-figures", o->no_figures, "tables only: no figures, renders or videos (no OSMesa needed)");
  CLI::Option* posterior = reproduce->add_flag(
      "--posterior", o->posterior,
      "first run the prediction bands' study (scenarios/paper/posterior.yaml) into -o's posterior/; without it the "
      "report reads the committed results/posterior/people.csv");
  reproduce->add_flag("--resume", o->resume, "with --posterior: keep the study's runs that completed")->needs(posterior);
  reproduce->add_option("--shard", o->shard, "with --posterior: run share K of N of the study's people, and no report; "
                                             "then one run with --resume (no --shard) gathers them")
      ->needs(posterior);
  reproduce->footer("Examples:\n  vfsim reproduce -j 2          # writes results/REPORT.md and one folder per experiment\n"
                    "  vfsim reproduce -j 2 --posterior --resume   # the conditioned bands too (about 10 minutes)");
  return reproduce;
}

CLI::App* AddCalibrate(CLI::App* app, Options* o) {
  CLI::App* calibrate = app->add_subcommand(
      "calibrate", "Fit scenario knobs to target errors (NLopt BOBYQA or Nelder-Mead), the runs of each point in parallel");
  calibrate->add_option("calibration", o->calibration_file, "calibration YAML file (scenarios/README.md, \"Calibration\")")
      ->required();
  calibrate->add_option("-o,--output", o->calibration_dir,
                        "output folder, new or empty: fit.yaml, evaluations.csv, objective.png")
      ->capture_default_str();
  calibrate->add_option("-j,--jobs", o->calibrate_jobs, "parallel runs within each point")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  calibrate->add_flag("--write", o->write_fit, "also write the fit to the file's `output:` (the fit the scenarios read)");
  calibrate->add_flag("--force", o->force, "replace -o if vfsim wrote it");
  AddPluginOption(calibrate, o);
  calibrate->footer(
      "Example:\n"
      "  vfsim calibrate scenarios/paper/calibration.yaml -j 2 -o out/fit --write   # refits scenarios/paper/fitted.yaml");
  return calibrate;
}

CLI::App* AddSchema(CLI::App* app, Options* o) {
  CLI::App* schema = app->add_subcommand("schema", "Print the scenario format: every field, default, unit and bounds");
  CLI::Option* md = schema->add_flag("--markdown", o->schema_markdown, "the field table of scenarios/README.md");
  CLI::Option* js = schema->add_flag("--json", o->schema_json,
                                     "a JSON Schema (draft 2020-12) for editors: scenarios/vfsim.schema.json");
  CLI::Option* ticks = schema->add_flag("--ticks", o->schema_ticks, "the columns of ticks.csv, as scenarios/README.md's table");
  schema->add_option("--kind", o->schema_kind, "which file's format: a scenario's, or one of vfsim's own files'")
      ->check(CLI::IsMember(vfsim::SchemaKinds()))
      ->capture_default_str();
  md->excludes(js);
  ticks->excludes(md)->excludes(js);
  AddPluginOption(schema, o);
  schema->footer(
      "Examples:\n"
      "  vfsim schema --markdown\n"
      "  vfsim schema --ticks\n"
      "  vfsim schema --kind calibration --markdown   # the calibration file's fields\n"
      "  vfsim schema --json > scenarios/vfsim.schema.json   # the committed copy; tests compare them\n"
      "  /usr/bin/python3 tools/update_docs.py               # every committed table and schema at once");
  return schema;
}

int Run(Options& o) {
  vfsim::Scenario s = vfsim::LoadScenario(o.file, o.name, o.sets);
  if (o.out_dir.empty()) o.out_dir = "runs/" + s.name;
  const bool existed = std::filesystem::exists(o.out_dir);
  vfsim::PrepareOutputDir(o.out_dir, "-o", Existing(o), /*can_resume=*/false);
  const std::shared_ptr<const vfsim::RobotModel> robot = vfsim::LoadRobot(s);  // the one loaded with it
  std::unique_ptr<vfsim::RunRenderer> renderer;
  if (!o.render.video_path.empty()) {
    try {  // a bad picture option or no OSMesa/ffmpeg: no folder left behind either
      vfsim::ParseSize(o.size, "--size", &o.render.frame.width, &o.render.frame.height);
      AimCamera(o, &o.render);
      renderer = vfsim::PrepareRender(s, *robot, &o.render);
    } catch (...) {
      if (!existed) std::filesystem::remove_all(o.out_dir);
      throw;
    }
  }
  const vfsim::RunOutcome out = vfsim::RunScenario(s, *robot, o.out_dir, &g_stop, renderer.get());
  if (renderer) renderer->Finish();
  using vfsim::Fixed;
  const vfsim::RunMetrics& m = out.metrics;
  std::printf("%s\n", (s.name + ": " + ToString(out.result.status) + vfsim::RunNote(out.result, s.loop) + ", " +
                       std::to_string(out.result.ticks) + " ticks, mean error " + Fixed(m.mean_pos_mm(), 4) + " mm / " +
                       Fixed(m.mean_ori_deg(), 5) + " deg, max " + Fixed(m.max_pos_mm, 4) + " mm / " +
                       Fixed(m.max_ori_deg, 5) + " deg -> " + o.out_dir)
                          .c_str());
  if (out.result.status == vfsim::RunStatus::kFault)
    std::fprintf(stderr, "fault at t = %s s: %s: %s\n", Fixed(out.result.fault_time_s, 4).c_str(),
                 ToString(out.result.fault), out.result.fault_detail.c_str());
  return ExitFor(out.result.status);
}

int Live(Options& o) {
  const vfsim::Scenario s = vfsim::LoadScenario(o.file, o.name, o.sets);
  vfsim::ParseSize(o.size, "--size", &o.live.width, &o.live.height);
  if (o.live.duration_s < 0) throw vfsim::InputError("--duration " + vfsim::ShortestDecimal(o.live.duration_s) + " (allowed: > 0 s, or 0: until Esc)");
  if (!o.live.record_dir.empty()) vfsim::PrepareOutputDir(o.live.record_dir, "--record", Existing(o), /*can_resume=*/false);
  o.live.interrupt = &g_stop;
  return vfsim::RunLive(s, o.live);
}

int Render(Options& o) {
  vfsim::ParseSize(o.size, "--size", &o.render.frame.width, &o.render.frame.height);
  const vfsim::Scenario s = vfsim::LoadScenario(o.file, o.name, o.sets);
  const std::shared_ptr<const vfsim::RobotModel> robot = vfsim::LoadRobot(s);
  AimCamera(o, &o.render);
  const std::unique_ptr<vfsim::RunRenderer> renderer = vfsim::PrepareRender(s, *robot, &o.render);
  const vfsim::RunResult r = vfsim::RenderScenario(s, *robot, renderer.get(), o.render, &g_stop);
  if (!o.render.video_path.empty())
    std::printf("%s: %s, %ld frames -> %s\n", s.name.c_str(), ToString(r.status), renderer->frames(),
                o.render.video_path.c_str());
  if (!o.render.still_path.empty())
    std::printf("%s: still at t = %s s -> %s\n", s.name.c_str(), vfsim::Fixed(o.render.still_at_s, 4).c_str(),
                o.render.still_path.c_str());
  return ExitFor(r.status);
}

// The exit code of a sweep's rows: a fault or an interruption is 3.
int ExitForRows(const std::vector<vfsim::SweepRow>& rows) {
  for (const vfsim::SweepRow& r : rows)
    if (!r.ran || r.summary.status != vfsim::RunStatus::kCompleted) return kFault;
  return kOk;
}

int Sweep(Options& o) {
  vfsim::SweepSpec spec;
  spec.file = o.file;
  spec.name = o.name;
  spec.sets = o.sets;
  for (const std::string& v : o.vary_texts) spec.varies.push_back(vfsim::ParseVary(v));
  spec.design = o.design;
  for (const std::string& b : o.bound_texts) spec.design.bounds.push_back(vfsim::ParseBound(b));
  spec.trials = o.trials;
  if (spec.varies.empty() && spec.design.samples == 0 && spec.trials == 1)
    throw vfsim::InputError("sweep: nothing varied (allowed: --vary key=values, --sample N --bounds key=low:high, "
                            "or --trials N above 1)");
  vfsim::SweepOptions options;
  options.jobs = o.jobs;
  options.shard = vfsim::ParseShard(o.shard);
  options.existing = Existing(o);
  options.tty = o.tty;
  options.progress_every_s = o.progress_every_s;
  options.stop = &g_stop;
  const vfsim::SweepResult r = vfsim::RunSweep(spec, options, o.out_dir);
  vfsim::PrintSweepTable(r.columns, r.rows, std::cout);
  return ExitForRows(r.rows);
}

int Merge(const Options& o) {
  std::vector<std::string> columns;
  const std::vector<vfsim::SweepRow> rows = vfsim::MergeSweeps(
      o.merge_dirs, o.out_dir, Existing(o), &columns, o.allow_missing);
  vfsim::PrintSweepTable(columns, rows, std::cout);
  return ExitForRows(rows);
}

int Plot(Options& o) {
  vfsim::ParseSize(o.plot_size, "--size", &o.plot.width, &o.plot.height);
  const int n = vfsim::PlotRuns(o.plot);
  std::printf("%d series -> %s\n", n, o.plot.out_png.c_str());
  return kOk;
}

int Calibrate(const Options& o) {
  const vfsim::Calibration c = vfsim::LoadCalibration(o.calibration_file);
  if (o.write_fit && c.output.empty())
    throw vfsim::InputError(o.calibration_file + ": --write needs the file's `output:` (allowed: output: FILE.yaml, "
                            "relative to the calibration file)");
  vfsim::PrepareOutputDir(o.calibration_dir, "-o", Existing(o), /*can_resume=*/false);
  std::string command = "vfsim calibrate " + o.calibration_file + " -j " + std::to_string(o.calibrate_jobs);
  if (o.write_fit) command += " --write";
  try {
    const vfsim::CalibrationResult r =
        vfsim::RunCalibration(c, o.calibrate_jobs, o.calibration_dir, o.write_fit, command, std::cout, &g_stop);
    if (r.stop_reason == "interrupted") {
      std::fprintf(stderr, "vfsim: calibration interrupted after %d evaluations: nothing written\n", r.evaluations);
      return kFault;
    }
  } catch (const vfsim::RenderError& e) {
    std::fprintf(stderr, "vfsim: cannot render the objective's plot: %s (the fit is written)\n", e.what());
    return kInternal;
  }
  return kOk;
}

int Schema(const Options& o) {
  if (!o.schema_markdown && !o.schema_json && !o.schema_ticks) {
    std::fprintf(stderr, "vfsim schema: one of --markdown, --json or --ticks is required\n");
    return kBadInput;
  }
  if (o.schema_ticks) {
    std::cout << vfsim::TickColumnsMarkdown();
    return kOk;
  }
  const vfsim::FieldDoc root = vfsim::FormatSchema(o.schema_kind);
  if (!o.schema_json) std::cout << vfsim::SchemaMarkdown(root);
  else if (o.schema_kind == "scenario") std::cout << vfsim::SchemaJson(root);
  else std::cout << vfsim::FormatSchemaJson(root, o.schema_kind, vfsim::FormatWhat(o.schema_kind));
  return kOk;
}

}  // namespace

namespace vfsim {

int Main(int argc, char** argv) {
  CLI::App app{"vfsim: virtual-fixture admittance control of a simulated PA10-6C (Castillo-Cruces & Wahrburg 2009)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("vfsim ") + VFSIM_VERSION + " (commit " + vfsim::GitCommit() + ")");
  app.footer("Exit codes: 0 success, 2 bad input, 3 a run stopped on a fault or was interrupted, 1 cannot render (no OSMesa or ffmpeg) or an internal error.");
  Options o;
  bool dry_run = false;
  app.add_flag("--dry-run", dry_run,
               "parse the command line and stop: nothing is read, loaded or written (the README's commands are "
               "checked so)");
  CLI::App* run = AddRun(&app, &o);
  CLI::App* render = AddRender(&app, &o);
  CLI::App* live = AddLive(&app, &o);
  CLI::App* sweep = AddSweep(&app, &o);
  CLI::App* merge = AddMerge(&app, &o);
  CLI::App* plot = AddPlot(&app, &o);
  CLI::App* reproduce = AddReproduce(&app, &o);
  CLI::App* calibrate = AddCalibrate(&app, &o);
  CLI::App* schema = AddSchema(&app, &o);
  CLI::App* study = AddStudy(&app, &o);
  // A first word that is no command and no flag: name it and the commands,
  // where CLI11 would only say that a subcommand is required.
  const std::vector<CLI::App*> commands = app.get_subcommands([](const CLI::App*) { return true; });
  if (argc > 1 && argv[1][0] != '-' &&
      std::none_of(commands.begin(), commands.end(), [&](const CLI::App* c) { return c->get_name() == argv[1]; })) {
    std::string names;
    for (const CLI::App* c : commands) names += (names.empty() ? "" : ", ") + c->get_name();
    std::fprintf(stderr, "vfsim: '%s' is not a command (allowed: %s; `vfsim --help` says what each does)\n", argv[1],
                 names.c_str());
    return kBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  if (*render && o.render.still_path.empty() && o.render.video_path.empty()) {
    std::fprintf(stderr, "vfsim render: one of --still PNG or --video MP4 is required\n");
    return kBadInput;
  }
  if (dry_run) {
    const std::vector<CLI::App*> chosen = app.get_subcommands();
    std::printf("vfsim %s: the command line parses (--dry-run: nothing read or written)\n",
                chosen.empty() ? "" : chosen.front()->get_name().c_str());
    return kOk;
  }
  // A video's ffmpeg that dies must not kill vfsim with SIGPIPE: the write fails instead.
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  o.tty = isatty(fileno(stderr));
  try {
    for (const std::string& p : o.plugins) {
      vfsim::AllowPlugin(p);
      vfsim::LoadPlugin(p, "--plugin");
    }
    if (*run) return Run(o);
    if (*render) return Render(o);
    if (*live) return Live(o);
    if (*sweep) return Sweep(o);
    if (*merge) return Merge(o);
    if (*plot) return Plot(o);
    if (*calibrate) return Calibrate(o);
    if (*schema) return Schema(o);
    if (*study) return Study(o, study);
    if (*reproduce)
      return vfsim::ReproducePaper(o.reproduce_dir, o.reproduce_trials, o.jobs, o.tty, &g_stop, std::cout,
                                   !o.no_figures, {o.posterior, o.resume, vfsim::ParseShard(o.shard)})
                 ? kOk
                 : kFault;
  } catch (const vfsim::InputError& e) {
    std::fprintf(stderr, "vfsim: %s\n", e.what());
    return kBadInput;
  } catch (const vfsim::RenderError& e) {
    std::fprintf(stderr, "vfsim: cannot render: %s\n", e.what());
    return kInternal;
  } catch (const vfsim::OutputError& e) {  // a full disk, a file-size limit: named, not "internal"
    std::fprintf(stderr, "vfsim: %s\n", e.what());
    return kInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfsim: internal error: %s\n", e.what());
    return kInternal;
  }
  return kInternal;
}

}  // namespace vfsim
