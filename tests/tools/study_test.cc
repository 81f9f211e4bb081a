// vfsim study: the order's balance, the study file's refusals (file:line),
// and a study interrupted mid-run that resumes to what an uninterrupted one
// wrote, losing no finished trial and keeping none another build ran.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "tests/source_tree.h"
#include "tests/tools/test_files.h"
#include "tools/experiment/study.h"

namespace vfsim {
namespace {
namespace fs = std::filesystem;

// Williams' square: over its rows each condition takes each place equally
// often, and each ordered pair of conditions is adjacent equally often (the
// first-order carry-over balanced), for an even and an odd count.
TEST(Study, TheLatinSquareIsBalancedForPlaceAndForWhatCameBefore) {
  for (const int n : {2, 3, 4, 5}) {
    const int rows = n % 2 ? 2 * n : n;
    std::map<std::pair<int, int>, int> place, follows;
    for (int r = 0; r < rows; ++r) {
      const std::vector<int> order = ConditionOrder(StudyOrder::kLatinSquare, n, r, 1);
      ASSERT_EQ(std::set<int>(order.begin(), order.end()).size(), static_cast<std::size_t>(n)) << "a permutation";
      for (int i = 0; i < n; ++i) ++place[{order[i], i}];
      for (int i = 1; i < n; ++i) ++follows[{order[i - 1], order[i]}];
    }
    for (int c = 0; c < n; ++c)
      for (int i = 0; i < n; ++i) EXPECT_EQ((place[{c, i}]), rows / n) << "n " << n << ": condition " << c << " place " << i;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        if (a != b) {
          EXPECT_EQ((follows[{a, b}]), rows / n) << "n " << n << ": " << a << " then " << b;
        }
  }
  // The file's order, and a shuffle that is the seed's.
  EXPECT_EQ(ConditionOrder(StudyOrder::kFixed, 3, 5, 1), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(ConditionOrder(StudyOrder::kRandom, 4, 2, 9), ConditionOrder(StudyOrder::kRandom, 4, 2, 9));
}

std::string Study(const std::string& extra, const std::string& participants = "participants: {simulated: 3}\n") {
  const std::string task = testing::SourceTree() + "/scenarios/paper/translational.yaml";
  return "kind: study\n"
         "tasks:\n  - {name: stroke, scenario: " + task + ", variant: none}\n"
         "conditions:\n"
         "  - {name: soft, set: {control.c_V: 0.015}}\n"
         "  - {name: softer, set: {control.c_V: 0.05}}\n"
         "trials: 2\n"
         "metrics: [metrics.err_pos_mm.mean]\n" + participants + extra;
}

void ExpectRefused(const std::string& text, const std::string& expected) {
  const std::string path = WriteTestFile("bad.study.yaml", text);
  try {
    (void)ReadStudy(path);
    ADD_FAILURE() << "taken: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(Study, ABadStudyFileIsRefusedAtItsLineWithWhatIsAllowed) {
  ExpectRefused(Study("colour: blue\n"), "bad.study.yaml:10: colour: unknown key (allowed: conditions, kind, metrics");
  ExpectRefused(Study("", "participants: {simulated: 3}\nmetrics: [x]\n"), "metrics");  // a key twice: YAML's refusal
  ExpectRefused(
      "kind: study\ntasks:\n  - {name: stroke, scenario: " + testing::SourceTree() +
          "/scenarios/paper/translational.yaml, variant: none}\nconditions:\n  - {name: a, set: {control.c_V: 0.01}}\n"
          "metrics: [metrics.err_pos_mm.mean, metrics.nope]\nparticipants: {simulated: 3}\n",
      "bad.study.yaml:6: metrics[1]: 'metrics.nope' is not a number of summary.json (allowed: metrics.err_pos_mm.mean");
  // A condition the scenario refuses: at the condition's line, with the scenario's own message.
  ExpectRefused(
      "kind: study\ntasks:\n  - {name: stroke, scenario: " + testing::SourceTree() +
          "/scenarios/paper/translational.yaml, variant: none}\nconditions:\n  - {name: a, set: {control.k_d: 7}}\n"
          "metrics: [metrics.err_pos_mm.mean]\nparticipants: {simulated: 3}\n",
      "bad.study.yaml:5: conditions[0].set: task stroke: ");
  ExpectRefused(Study("", "participants: {simulated: 3, ids: [P01]}\n"), "participants: give ids or simulated, one of them");
  ExpectRefused(Study("", "participants: {ids: [P01, P01]}\n"), "participants.ids[1]: 'P01' (allowed: a new id");
  ExpectRefused(Study("order: zigzag\n"), "order: 'zigzag'");
  ExpectRefused("kind: fit\n", "is a fit");
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Stopped once four trials have finished (the test waits for that state in
// the folder, not for a time), the study keeps every finished trial and
// leaves no half-written one; run again, it runs only the rest, and its
// table is the uninterrupted study's, byte for byte.
TEST(Study, AnInterruptedStudyResumesWithoutLosingAFinishedTrial) {
  const StudyFile study = ReadStudy(WriteTestFile("two.study.yaml", Study("")));
  ASSERT_EQ(PlanStudy(study).size(), 12u);  // 3 participants x 2 conditions x 2 trials
  StudyRunOptions quiet;
  quiet.progress = false;
  quiet.jobs = 2;
  const std::string whole = TestDir() + "/whole", cut = TestDir() + "/cut";
  const StudyRunReport all = RunStudy(study, quiet, whole);
  EXPECT_EQ(all.ran, 12);
  EXPECT_FALSE(all.interrupted);

  std::atomic<bool> stop{false};
  const auto finished = [&](const std::string& dir) {
    int n = 0;
    if (fs::exists(dir))
      for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.path().filename() == "summary.json";
    return n;
  };
  std::thread watcher([&] {
    while (finished(cut) < 4 && !stop) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    stop = true;
  });
  StudyRunOptions stopping = quiet;
  stopping.stop = &stop;
  const StudyRunReport first = RunStudy(study, stopping, cut);
  stop = true;
  watcher.join();
  EXPECT_TRUE(first.interrupted);
  EXPECT_GE(first.ran, 4);
  EXPECT_LT(first.ran, 12);
  // No trial folder without its summary: what was in progress is gone.
  for (const auto& e : fs::recursive_directory_iterator(cut))
    if (e.path().filename() == "scenario.yaml") {
      EXPECT_TRUE(fs::exists(e.path().parent_path() / "summary.json")) << e.path();
    }
  const StudyRunReport second = RunStudy(study, quiet, cut);
  EXPECT_EQ(second.kept, first.ran);
  EXPECT_EQ(second.ran, 12 - first.ran);
  EXPECT_EQ(ReadText(fs::path(cut) / "trials.csv"), ReadText(fs::path(whole) / "trials.csv"));
  // A trial another build ran is not this build's to keep: it runs again.
  fs::path one;
  for (const auto& e : fs::recursive_directory_iterator(cut))
    if (e.path().filename() == "summary.json") one = e.path();
  std::string text = ReadText(one);
  const std::size_t at = text.find("\"git_commit\": \"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 15, "another-build-");
  std::ofstream(one) << text;
  const StudyRunReport third = RunStudy(study, quiet, cut);
  EXPECT_EQ(third.kept, 11);
  EXPECT_EQ(third.ran, 1);
  EXPECT_EQ(ReadText(fs::path(cut) / "trials.csv"), ReadText(fs::path(whole) / "trials.csv"));
  // Another study's plan in the folder is refused, not mixed in.
  StudyFile other = study;
  other.seed = 2;
  EXPECT_THROW(RunStudy(other, quiet, cut), InputError);
}

}  // namespace
}  // namespace vfsim
