// vfsim: run one scenario, sweep many, or reproduce the paper's experiments.
// Exit codes: 0 success, 2 bad input, 3 a run stopped on a fault, 1 internal error.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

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
  app.footer("Exit codes: 0 success, 2 bad input, 3 a run stopped on a fault, 1 internal error.");

  std::string file, name, out_dir;
  std::vector<std::string> sets, vary_texts;
  int trials = 1, jobs = 1;

  CLI::App* run = app.add_subcommand("run", "Run one scenario");
  run->add_option("scenario", file, "scenario YAML file")->required()->check(CLI::ExistingFile);
  run->add_option("--name", name, "which scenario of a file that holds several");
  run->add_option("-o,--output", out_dir, "output folder (default: runs/<name>)");
  run->add_option("--set", sets, "override a field: key=value, nested keys with dots (repeatable)");
  run->footer(
      "Examples:\n"
      "  vfsim run scenarios/paper/translational.yaml --name autonomous -o out/auto\n"
      "  vfsim run scenarios/paper/translational.yaml --name none --set control.c_V=0.1 --set seed=7\n"
      "  vfsim run out/auto/scenario.yaml -o out/again      # repeats a run exactly");

  CLI::App* sweep = app.add_subcommand("sweep", "Run the product of varied values, several seeds each, in parallel");
  sweep->add_option("scenario", file, "scenario YAML file")->required()->check(CLI::ExistingFile);
  sweep->add_option("--name", name, "which scenario of a file that holds several");
  sweep->add_option("--vary", vary_texts, "key=v1,v2,... (repeatable; the product is run)")->required();
  sweep->add_option("--trials", trials, "seeds per point: seed, seed+1, ...")->check(CLI::Range(1, 10000));
  sweep->add_option("-j,--jobs", jobs, "parallel runs")->check(CLI::Range(1, 256));
  sweep->add_option("-o,--output", out_dir, "output folder")->required();
  sweep->add_option("--set", sets, "override a field for every run: key=value");
  sweep->footer(
      "Example:\n"
      "  vfsim sweep scenarios/paper/kd_sweep.yaml --vary control.k_d=0,0.5,0.9 --trials 5 -j 2 -o out/kd");

  CLI::App* reproduce = app.add_subcommand("reproduce", "Reproduce the paper's experiments, tables and report");
  std::string reproduce_dir = VFSIM_SOURCE_DIR "/results";
  reproduce->add_option("-o,--output", reproduce_dir, "output folder (default: the checkout's results/)");
  reproduce->add_option("-j,--jobs", jobs, "parallel runs")->check(CLI::Range(1, 256));
  reproduce->add_option("--trials", trials, "seeds per row (at least 5 for the report)")->check(CLI::Range(1, 1000));
  reproduce->footer("Example:\n  vfsim reproduce -j 2          # writes results/REPORT.md and one folder per experiment");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const bool tty = isatty(fileno(stderr));
  try {
    if (*run) {
      vfsim::Scenario s = vfsim::LoadScenario(file, name, sets);
      if (out_dir.empty()) out_dir = "runs/" + s.name;
      const std::shared_ptr<vfsim::RobotModel> robot = vfsim::LoadRobot(s);
      const vfsim::RunOutcome o = vfsim::RunScenario(s, *robot, out_dir, &g_stop);
      std::printf("%s: %s, %ld ticks, mean error %.4f mm / %.5f deg, max %.4f mm / %.5f deg -> %s\n",
                  s.name.c_str(), ToString(o.result.status), o.result.ticks, o.metrics.mean_pos_mm(),
                  o.metrics.mean_ori_deg(), o.metrics.max_pos_mm, o.metrics.max_ori_deg, out_dir.c_str());
      if (o.result.status == vfsim::RunStatus::kFault)
        std::fprintf(stderr, "fault at t = %.4f s: %s: %s\n", o.result.fault_time_s, ToString(o.result.fault),
                     o.result.fault_detail.c_str());
      return ExitFor(o.result.status);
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
    if (*reproduce) {
      return vfsim::ReproducePaper(reproduce_dir, std::max(trials, 5), jobs, tty, &g_stop, std::cout) ? kOk : kFault;
    }
  } catch (const vfsim::InputError& e) {
    std::fprintf(stderr, "vfsim: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfsim: internal error: %s\n", e.what());
    return kInternal;
  }
  return kInternal;
}
