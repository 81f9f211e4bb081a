// vfsim: run one scenario, sweep many, or reproduce the paper's experiments.
// Exit codes: 0 success, 2 bad input, 3 a fault or an interruption, 1 cannot render or internal error.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "tools/calibration.h"
#include "tools/experiment.h"
#include "tools/paper_report.h"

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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vfsim: virtual-fixture admittance control of a simulated PA10-6C (Castillo-Cruces & Wahrburg 2009)"};
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 2 bad input, 3 a run stopped on a fault or was interrupted, 1 cannot render (no OSMesa or ffmpeg) or an internal error.");

  std::string file, name, out_dir, size = "1280x720";
  vfsim::RenderRequest render_req;
  // The picture options, shared by `render` and `run --video`.
  const auto add_picture_options = [&](CLI::App* cmd) {
    cmd->add_option("--size", size, "frame size WxH (default 1280x720)");
    cmd->add_option("--fps", render_req.fps, "video frames per second of simulated time (default 30)");
    cmd->add_option("--camera", render_req.frame.camera,
                    "a camera of the model: overview (default), side, translational, pivot, or free");
    cmd->add_flag("--shadows", render_req.frame.look.shadows, "cast shadows (slow under software GL)");
    cmd->add_flag("--reflections", render_req.frame.look.reflections, "reflect on the floor (slow likewise)");
  };
  std::vector<std::string> sets, vary_texts;
  int trials = 1, jobs = 1;
  // What names the scenario, the same for run, render and sweep.
  const auto add_scenario_options = [&](CLI::App* cmd, const std::string& set_help) {
    cmd->add_option("scenario", file, "scenario YAML file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--name", name, "which scenario of a file that holds several");
    cmd->add_option("--set", sets, set_help);
  };

  CLI::App* run = app.add_subcommand("run", "Run one scenario");
  add_scenario_options(run, "override a field: key=value, nested keys with dots (repeatable)");
  run->add_option("-o,--output", out_dir, "output folder (default: runs/<name>)");
  run->add_option("--video", render_req.video_path, "also render the run to this H.264 .mp4");
  add_picture_options(run);
  run->footer(
      "Examples:\n"
      "  vfsim run scenarios/paper/translational.yaml --name autonomous -o out/auto\n"
      "  vfsim run scenarios/paper/translational.yaml --name none --set control.c_V=0.1 --set seed=7\n"
      "  vfsim run out/auto/scenario.yaml -o out/again      # repeats a run exactly");

  CLI::App* render = app.add_subcommand("render", "Render a scenario offscreen: a still or a video (no result folder)");
  add_scenario_options(render, "override a field: key=value (repeatable)");
  CLI::Option* still_opt = render->add_option("--still", render_req.still_path, "write one PNG frame");
  render->add_option("--at", render_req.still_at_s, "run time of the still, s (default: the end)")
      ->needs(still_opt)
      ->check(CLI::Range(0.0, 36000.0));
  CLI::Option* video_opt = render->add_option("--video", render_req.video_path, "write an H.264 .mp4 of the run");
  still_opt->excludes(video_opt);
  add_picture_options(render);
  render->footer(
      "Examples:\n"
      "  vfsim render scenarios/paper/pivot.yaml --name autonomous --still pivot.png --at 4 --camera pivot\n"
      "  vfsim render scenarios/paper/translational.yaml --name none --video none.mp4 --size 640x480");

  CLI::App* sweep = app.add_subcommand("sweep", "Run the product of varied values, several seeds each, in parallel");
  add_scenario_options(sweep, "override a field for every run: key=value");
  sweep->add_option("--vary", vary_texts, "key=v1,v2,... (repeatable; the product is run)")->required();
  sweep->add_option("--trials", trials, "seeds per point: seed, seed+1, ...")->check(CLI::Range(1, 10000));
  sweep->add_option("-j,--jobs", jobs, "parallel runs")->check(CLI::Range(1, 256));
  sweep->add_option("-o,--output", out_dir, "output folder")->required();
  sweep->footer(
      "Example:\n"
      "  vfsim sweep scenarios/paper/kd_sweep.yaml --vary control.k_d=0,0.5,0.9 --trials 5 -j 2 -o out/kd");

  CLI::App* reproduce = app.add_subcommand("reproduce", "Reproduce the paper's experiments, tables and report");
  std::string reproduce_dir = VFSIM_SOURCE_DIR "/results";
  reproduce->add_option("-o,--output", reproduce_dir, "output folder (default: the checkout's results/)");
  reproduce->add_option("-j,--jobs", jobs, "parallel runs")->check(CLI::Range(1, 256));
  reproduce->add_option("--trials", trials, "seeds per row (at least 5 for the report)")->check(CLI::Range(1, 1000));
  bool no_figures = false;
  reproduce->add_flag("--no-figures", no_figures, "tables only: no figures, renders or videos (no OSMesa needed)");
  reproduce->footer("Example:\n  vfsim reproduce -j 2          # writes results/REPORT.md and one folder per experiment");

  CLI::App* calibrate = app.add_subcommand(
      "calibrate", "Fit scenario knobs to target errors (NLopt BOBYQA or Nelder-Mead), the runs of each point in parallel");
  std::string calibration_file, calibration_dir = "calibration";
  bool write_fit = false;
  int calibrate_jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  calibrate->add_option("calibration", calibration_file, "calibration YAML file (scenarios/README.md, \"Calibration\")")
      ->required()
      ->check(CLI::ExistingFile);
  calibrate->add_option("-o,--output", calibration_dir, "output folder: fit.yaml, evaluations.csv, objective.png")
      ->capture_default_str();
  calibrate->add_option("-j,--jobs", calibrate_jobs, "parallel runs within each point")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  calibrate->add_flag("--write", write_fit, "also write the fit to the file's `output:` (the fit the scenarios read)");
  calibrate->footer(
      "Example:\n"
      "  vfsim calibrate scenarios/paper/calibration.yaml -j 2 -o out/fit --write   # refits scenarios/paper/fitted.yaml");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  if (*render && render_req.still_path.empty() && render_req.video_path.empty()) {
    std::fprintf(stderr, "vfsim render: one of --still PNG or --video MP4 is required\n");
    return kBadInput;
  }
  // A video's ffmpeg that dies must not kill vfsim with SIGPIPE: the write fails instead.
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const bool tty = isatty(fileno(stderr));
  try {
    if (*run) {
      vfsim::Scenario s = vfsim::LoadScenario(file, name, sets);
      if (out_dir.empty()) out_dir = "runs/" + s.name;
      const std::shared_ptr<const vfsim::RobotModel> robot = vfsim::LoadRobot(s);
      std::unique_ptr<vfsim::RunRenderer> renderer;
      if (!render_req.video_path.empty()) {
        vfsim::ParseSize(size, "--size", &render_req.frame.width, &render_req.frame.height);
        renderer = vfsim::PrepareRender(s, *robot, &render_req);
      }
      const vfsim::RunOutcome o = vfsim::RunScenario(s, *robot, out_dir, &g_stop, renderer.get());
      if (renderer) renderer->Finish();
      std::printf("%s: %s%s, %ld ticks, mean error %.4f mm / %.5f deg, max %.4f mm / %.5f deg -> %s\n",
                  s.name.c_str(), ToString(o.result.status), vfsim::FixtureViolationNote(o.result, s.loop).c_str(),
                  o.result.ticks, o.metrics.mean_pos_mm(), o.metrics.mean_ori_deg(), o.metrics.max_pos_mm,
                  o.metrics.max_ori_deg, out_dir.c_str());
      if (o.result.status == vfsim::RunStatus::kFault)
        std::fprintf(stderr, "fault at t = %.4f s: %s: %s\n", o.result.fault_time_s, ToString(o.result.fault),
                     o.result.fault_detail.c_str());
      return ExitFor(o.result.status);
    }
    if (*render) {
      vfsim::ParseSize(size, "--size", &render_req.frame.width, &render_req.frame.height);
      const vfsim::Scenario s = vfsim::LoadScenario(file, name, sets);
      const std::shared_ptr<const vfsim::RobotModel> robot = vfsim::LoadRobot(s);
      const std::unique_ptr<vfsim::RunRenderer> renderer = vfsim::PrepareRender(s, *robot, &render_req);
      const vfsim::RunResult r = vfsim::RenderScenario(s, *robot, renderer.get(), render_req, &g_stop);
      if (!render_req.video_path.empty())
        std::printf("%s: %s, %ld frames -> %s\n", s.name.c_str(), ToString(r.status), renderer->frames(),
                    render_req.video_path.c_str());
      else
        std::printf("%s: still at t = %.4f s -> %s\n", s.name.c_str(), render_req.still_at_s,
                    render_req.still_path.c_str());
      return ExitFor(r.status);
    }
    if (*sweep) {
      std::vector<vfsim::Vary> varies;
      for (const std::string& v : vary_texts) varies.push_back(vfsim::ParseVary(v));
      const auto runs = vfsim::RunSweep(file, name, sets, varies, trials, jobs, out_dir, tty, &g_stop);
      vfsim::PrintSweepTable(runs, varies, std::cout);
      vfsim::RunStatus worst = vfsim::RunStatus::kCompleted;
      for (const auto& r : runs) {
        if (!r.ran) worst = vfsim::RunStatus::kInterrupted;
        else if (r.outcome.result.status != vfsim::RunStatus::kCompleted) worst = r.outcome.result.status;
      }
      return ExitFor(worst);
    }
    if (*calibrate) {
      const vfsim::Calibration c = vfsim::LoadCalibration(calibration_file);
      if (write_fit && c.output.empty())
        throw vfsim::InputError(calibration_file + ": --write needs the file's `output:` (allowed: output: FILE.yaml, "
                                "relative to the calibration file)");
      std::string command = "vfsim calibrate " + calibration_file + " -j " + std::to_string(calibrate_jobs);
      if (write_fit) command += " --write";
      try {
        const vfsim::CalibrationResult r =
            vfsim::RunCalibration(c, calibrate_jobs, calibration_dir, write_fit, command, std::cout, &g_stop);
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
    if (*reproduce) {
      return vfsim::ReproducePaper(reproduce_dir, std::max(trials, 5), jobs, tty, &g_stop, std::cout, !no_figures)
                 ? kOk
                 : kFault;
    }
  } catch (const vfsim::InputError& e) {
    std::fprintf(stderr, "vfsim: %s\n", e.what());
    return kBadInput;
  } catch (const vfsim::RenderError& e) {
    std::fprintf(stderr, "vfsim: cannot render: %s\n", e.what());
    return kInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfsim: internal error: %s\n", e.what());
    return kInternal;
  }
  return kInternal;
}
