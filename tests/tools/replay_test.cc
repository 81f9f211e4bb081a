// Record and replay (README, "Be the hand"): a run driven by an input from
// outside the loop (what `vfsim live` does with a device) is recorded as
// input.csv, and the recorded scenario with `hand.replay` repeats its
// ticks.csv byte for byte; input.csv is checked at load like any input.
// Release speed; label 'fault' (whole runs).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/tools/test_files.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/run_output.h"
#include "tools/scenario/input_csv.h"

namespace vfsim {
namespace {

namespace fs = std::filesystem;

// A person in code: a spring from the grip to a point that moves along base
// y and, half as fast, along x (across a line fixture along y), plus `push_N`
// straight down.
class Spring final : public HandInput {
 public:
  explicit Spring(double push_N = 0) : push_N_(push_N) {}
  Vec6 Wrench(long, double t, const Transform& T_grip, const Vec6& twist) override {
    if (!anchor_) anchor_ = T_grip.p;
    const Vec3 goal = *anchor_ + Vec3(0.5, 1, 0) * 0.04 * std::sin(t);
    Vec6 w = Vec6::Zero();
    w.head<3>() = 300 * (goal - T_grip.p) - 10 * twist.head<3>() - Vec3(0, 0, push_N_);
    return w;
  }

 private:
  double push_N_;
  std::optional<Vec3> anchor_;
};

const char* kLine =
    "duration_s: 30\n"
    "fixture: {units: [{kind: linear, frame: base, direction: [0, 1, 0]}]}\n"
    "control: {mode: autonomous}\n";

TEST(Replay, ARecordedInputRepeatsTheRunByteForByte) {
  const std::string dir = TestDir();
  const Scenario s = LoadScenario(WriteTestFile("line.yaml", kLine), "", {});
  const auto robot = LoadRobot(s);
  Spring hand;
  std::atomic<bool> stop{false};
  // Stopped by a sink after 600 ticks (3 s), as a user's key would.
  struct StopAfter : TickSink {
    std::atomic<bool>* stop;
    void OnTick(const TickRecord& r) override {
      if (r.tick + 1 >= 600) *stop = true;
    }
  } stopper;
  stopper.stop = &stop;
  const RunOutcome live = RunWithInput(s, *robot, &hand, dir + "/live", &stop, &stopper);
  EXPECT_EQ(live.result.status, RunStatus::kCompleted) << "the user's end of a live run is its own end";
  EXPECT_EQ(live.result.ticks, 600);
  EXPECT_GT(live.metrics.max_travel_mm, 20);  // it moved along the line
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir + "/live/summary.json"));
  EXPECT_EQ(summary["hand_input"]["source"], "input");
  EXPECT_EQ(summary["hand_input"]["capped"]["steps"], 0);

  const Scenario again = LoadScenario(dir + "/live/scenario.yaml", "", {"hand.replay.file=input.csv"});
  ASSERT_NE(again.loop.hand_replay, nullptr);
  EXPECT_EQ(static_cast<long>(again.loop.hand_replay->wrench_B.size()), live.result.steps);
  const RunOutcome replay = RunScenario(again, *LoadRobot(again), dir + "/replay", nullptr);
  EXPECT_EQ(replay.result.status, RunStatus::kCompleted);
  const std::string a = Slurp(dir + "/live/ticks.csv"), b = Slurp(dir + "/replay/ticks.csv");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "the replay's ticks.csv differs from the live run's";
  // The same human input against another controller: the same pushes, other motion.
  const Scenario softer = LoadScenario(dir + "/live/scenario.yaml", "", {"hand.replay.file=input.csv", "control.c_V=0.5"});
  RunScenario(softer, *LoadRobot(softer), dir + "/softer", nullptr);
  EXPECT_NE(Slurp(dir + "/softer/ticks.csv"), a);
}

// The person switches the law's mode mid-run (the window's keys): the
// switch is recorded with the input, and the replay switches at the same step.
// A live run ended by its user (the stop flag alone) completed; one stopped by
// a signal (the interrupt flag set as well) was interrupted: the summary says
// which, and `vfsim live` exits 0 or 3 by it.
TEST(Replay, AUsersEndOfALiveRunIsCompletedAndASignalsIsInterrupted) {
  const std::string dir = TestDir();
  const Scenario s = LoadScenario(WriteTestFile("line.yaml", kLine), "", {});
  const auto robot = LoadRobot(s);
  for (const bool signal : {false, true}) {
    Spring hand;
    std::atomic<bool> stop{false}, interrupt{signal};
    struct StopAfter : TickSink {
      std::atomic<bool>* stop;
      void OnTick(const TickRecord& r) override {
        if (r.tick + 1 >= 100) *stop = true;
      }
    } stopper;
    stopper.stop = &stop;
    const std::string out = dir + (signal ? "/signal" : "/esc");
    const RunOutcome o = RunWithInput(s, *robot, &hand, out, &stop, &stopper, &interrupt);
    EXPECT_EQ(o.result.status, signal ? RunStatus::kInterrupted : RunStatus::kCompleted);
    EXPECT_EQ(o.result.ticks, 100);
    const nlohmann::json summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
    EXPECT_EQ(summary["status"], signal ? "interrupted" : "completed");
  }
}

TEST(Replay, AModeSwitchIsRecordedAndReplayedAtItsStep) {
  const std::string dir = TestDir();
  const Scenario s = LoadScenario(WriteTestFile("line.yaml", kLine), "", {});
  struct Switching final : HandInput {
    Spring spring;
    Vec6 Wrench(long n, double t, const Transform& T, const Vec6& v) override { return spring.Wrench(n, t, T, v); }
    std::optional<CompensationMode> RequestedMode(long step) override {
      if (step == 1538) return CompensationMode::kNone;     // at 1 s: compensation off
      if (step == 3076) return CompensationMode::kManual;   // at 2 s: Bettini's
      return std::nullopt;
    }
  } hand;
  std::atomic<bool> stop{false};
  Scenario three = s;
  three.duration_s = 3;
  RunWithInput(three, *LoadRobot(s), &hand, dir + "/live", &stop);
  const auto ticks = ReadTicks(dir + "/live/ticks.csv");  // mode as its ActiveLaw value
  EXPECT_EQ(ticks.at("mode")[100], static_cast<double>(ActiveLaw::kAutonomous));
  EXPECT_EQ(ticks.at("mode")[300], static_cast<double>(ActiveLaw::kNone));
  EXPECT_EQ(ticks.at("mode")[500], static_cast<double>(ActiveLaw::kManual));
  const std::string csv = Slurp(dir + "/live/input.csv");
  EXPECT_NE(csv.find("\n1537,"), std::string::npos);
  EXPECT_NE(csv.substr(csv.find("\n1537,")).find(",autonomous\n1538,"), std::string::npos);
  EXPECT_NE(csv.find(",none\n3076,"), std::string::npos);
  const Scenario again = LoadScenario(dir + "/live/scenario.yaml", "", {"hand.replay.file=input.csv"});
  RunScenario(again, *LoadRobot(again), dir + "/replay", nullptr);
  EXPECT_TRUE(Slurp(dir + "/live/ticks.csv") == Slurp(dir + "/replay/ticks.csv"));
}

// A recorded session writes its tick log as the scenario's record block says,
// as `vfsim run` does: ticks.npy for format npy, none for ticks: false (its
// input.csv is still recorded: that is what replays it).
TEST(Replay, ARecordedSessionWritesTheTickLogItsRecordBlockAsksFor) {
  const std::string dir = TestDir();
  const std::string file = WriteTestFile("line.yaml", kLine);
  std::atomic<bool> stop{false};
  Spring hand;
  const Scenario npy = LoadScenario(file, "", {"duration_s=0.5", "record.format=npy"});
  RunWithInput(npy, *LoadRobot(npy), &hand, dir + "/npy", &stop);
  EXPECT_FALSE(fs::exists(dir + "/npy/ticks.csv"));
  ASSERT_TRUE(fs::exists(dir + "/npy/ticks.npy.json"));
  EXPECT_EQ(ReadTicks(dir + "/npy/ticks.npy").at("t").size(), 100u);  // 0.5 s at 200 Hz
  Spring again;
  const Scenario none = LoadScenario(file, "", {"duration_s=0.5", "record.ticks=false"});
  RunWithInput(none, *LoadRobot(none), &again, dir + "/none", &stop);
  EXPECT_FALSE(fs::exists(dir + "/none/ticks.csv"));
  EXPECT_FALSE(fs::exists(dir + "/none/ticks.npy"));
  EXPECT_TRUE(fs::exists(dir + "/none/input.csv"));
  EXPECT_TRUE(fs::exists(dir + "/none/summary.json"));
}

TEST(Replay, AnInputBeyondTheEffortCapIsCutAndTheCutReplaysUnchanged) {
  const std::string dir = TestDir();
  const Scenario s = LoadScenario(WriteTestFile("line.yaml", std::string(kLine) + "hand: {effort: {max_force_N: 20}}\n"),
                                  "", {});
  Spring hand(/*push_N=*/60);  // far beyond the 20 N cap
  std::atomic<bool> stop{false};
  Scenario two = s;
  two.duration_s = 2;
  const RunOutcome live = RunWithInput(two, *LoadRobot(s), &hand, dir + "/live", &stop);
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir + "/live/summary.json"));
  EXPECT_GT(summary["hand_input"]["capped"]["steps"].get<long>(), 1000);
  const auto ticks = ReadTicks(dir + "/live/ticks.csv");
  for (std::size_t i = 0; i < ticks.at("hand_fx").size(); ++i)
    ASSERT_LE(std::hypot(ticks.at("hand_fx")[i], ticks.at("hand_fy")[i], ticks.at("hand_fz")[i]), 20 * (1 + 1e-12));
  const Scenario again = LoadScenario(dir + "/live/scenario.yaml", "", {"hand.replay.file=input.csv"});
  RunScenario(again, *LoadRobot(again), dir + "/replay", nullptr);
  EXPECT_TRUE(Slurp(dir + "/live/ticks.csv") == Slurp(dir + "/replay/ticks.csv"));
  const nlohmann::json replayed = nlohmann::json::parse(std::ifstream(dir + "/replay/summary.json"));
  EXPECT_EQ(replayed["hand_input"]["capped"]["steps"], 0);  // cut once, passed unchanged
}

TEST(Replay, ABadInputCsvIsRefusedAtItsLine) {
  const std::string head = std::string(kInputCsvVersionLine) + "\n" + kInputCsvHeader + "\n";
  const std::string dt = "0.000650195058517555";
  const auto refusal = [&](const std::string& csv) {
    WriteTestFile("input.csv", csv);
    return ScenarioRefusal(WriteTestFile("r.yaml", std::string(kLine) + "hand: {replay: {file: input.csv}}\n"));
  };
  EXPECT_NE(refusal("t,x\n").find("input.csv:1: not a vfsim input.csv"), std::string::npos) << refusal("t,x\n");
  EXPECT_NE(refusal("# vfsim input.csv v2: later\n" + std::string(kInputCsvHeader) + "\n").find("another version"),
            std::string::npos);
  EXPECT_NE(refusal(head + "0,0,1,0,0,0,0,0,none\n2,0.0013,1,0,0,0,0,0,none\n").find("input.csv:4: step: 2 (allowed: 1"),
            std::string::npos)
      << refusal(head + "0,0,1,0,0,0,0,0,none\n2,0.0013,1,0,0,0,0,0,none\n");
  EXPECT_NE(refusal(head + "0,0,1,0,0,0,0,0,none\n1,0.001,1,0,0,0,0,0,none\n").find("input.csv:4: t_s: 0.001 is not step x"),
            std::string::npos);
  EXPECT_NE(refusal(head + "0,0,nan,0,0,0,0,0,none\n").find("input.csv:3: fx_N: 'nan' is not a number"), std::string::npos);
  EXPECT_NE(refusal(head + "0,0,0,0,-25,0,0,0,none\n").find("input.csv:3: a force of 25 N (allowed: at most hand.effort.max_force_N, 20 N)"),
            std::string::npos);
  EXPECT_NE(refusal(head).find("no rows"), std::string::npos);
  EXPECT_NE(refusal(head + "0,0,1,0,0,0,0,0,none,9\n").find("more than 9 columns"), std::string::npos);
  EXPECT_NE(refusal(head + "0,0,1,0,0,0,0,0\n").find("input.csv:3: mode: missing (allowed: none, manual, autonomous, combined)"),
            std::string::npos);
  EXPECT_NE(refusal(head + "0,0,1,0,0,0,0,0,fast\n").find("mode: 'fast' is not one of the modes"), std::string::npos);
  // Each names where the scenario asked for it.
  EXPECT_NE(refusal(head).find("[read for hand.replay.file at "), std::string::npos) << refusal(head);
  // A good one loads, and so does the step after it.
  EXPECT_EQ(refusal(head + "0,0,1,0,0,0,0,0,none\n1," + dt + ",1,0,0,0,0,0,manual\n"), "");
  EXPECT_NE(ScenarioRefusal(WriteTestFile("off.yaml", std::string(kLine) + "hand: {enabled: false, replay: {file: input.csv}}\n"))
                .find("hand.replay: given with hand.enabled: false"),
            std::string::npos);
}

}  // namespace
}  // namespace vfsim
