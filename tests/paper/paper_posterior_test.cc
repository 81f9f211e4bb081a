// The prediction bands conditioned on the None rows (tools/paper/paper_posterior.h):
// who is kept, that people.csv is read back as written and is refused as
// stale once its inputs change, and that a study run in two shards and then
// gathered with --resume is the study run at once.
#include "tools/paper/paper_posterior.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cctype>
#include <cstring>
#include <sstream>

#include "tests/source_tree.h"
#include "tools/paper/paper_ledger.h"
#include "tools/paper/paper_runs.h"
#include "tools/scenario/scenario_reader.h"

namespace vfsim {
namespace {

namespace fs = std::filesystem;

const std::string kDir = vfsim::testing::SourceTree() + "/scenarios/paper";

const PaperValues& Paper() {
  static const PaperValues paper = ReadPaperValues(kDir + "/paper_values.yaml");
  return paper;
}

// A person whose None cells are the paper's times `factor`.
Person AtFactor(double factor) {
  Person p;
  p.variant = "documented";
  for (const std::string& cell : PosteriorCells()) p.cells[cell] = 1;
  p.cells["translational/none/pos"] = factor * Paper().table1.at("none").pos_mm;
  p.cells["translational/none/ori"] = Paper().table1.at("none").ori_deg / factor;
  p.cells["pivot/none/pos"] = Paper().table2.at("none").pos_mm;
  p.cells["pivot/none/ori"] = Paper().table2.at("none").ori_deg;
  return p;
}

TEST(Posterior, KeepsThePeopleWhoseNoneCellsAreWithinTheToleranceEitherWay) {
  EXPECT_TRUE(KeptBy(AtFactor(2.4), Paper(), 2.5));
  EXPECT_FALSE(KeptBy(AtFactor(2.6), Paper(), 2.5));
  EXPECT_TRUE(KeptBy(AtFactor(1), Paper(), 1.01));
  Person faulted = AtFactor(1);
  faulted.cells.erase("pivot/none/ori");  // the run faulted: nothing to condition on
  EXPECT_FALSE(KeptBy(faulted, Paper(), 2.5));
  Person predicted_off = AtFactor(1);
  predicted_off.cells["pivot/autonomous/pos"] = 1e6;  // a predicted cell never decides
  EXPECT_TRUE(KeptBy(predicted_off, Paper(), 2.5));
}

TEST(Posterior, TheStudyFileStatesItsToleranceAndWhy) {
  const PosteriorStudy s = ReadPosteriorStudy(kDir + "/posterior.yaml");
  EXPECT_GE(s.draws, 256);
  EXPECT_GT(s.tolerance, 1);
  EXPECT_FALSE(s.tolerance_basis.empty());
  EXPECT_FALSE(s.uncited.empty());
}

// A bad study file is refused at load, naming the file, the line, the key and
// what is allowed, as a bad scenario is.
// What `read` says of a file holding `text` (its InputError), or "(accepted)".
template <typename Read>
std::string Refusal(const std::string& file, const std::string& text, Read read) {
  fs::create_directories(fs::path(file).parent_path());
  std::ofstream(file) << text;
  try {
    read(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Posterior, ABadStudyFileIsRefusedNamingFileLineKeyAndTheAllowedValues) {
  const auto refusal = [](const std::string& text) {
    return Refusal(::testing::TempDir() + "/vfsim_posterior_bad/study.yaml", text, ReadPosteriorStudy);
  };
  const std::string ok = "kind: posterior\ntolerance: {factor: 2, basis: why}\n";
  EXPECT_EQ(refusal(ok), "(accepted)");
  struct Case {
    std::string text, expect;
  } cases[] = {
      {"kind: posterior\n", "tolerance"},
      {"kind: posterior\ntolerance: {factor: 0.5, basis: why}\n", "study.yaml:2: tolerance.factor: 0.5 is out of range"},
      {"kind: posterior\ntolerance: {factor: 2}\n", "tolerance.basis"},
      {ok + "draws: 4\n", "study.yaml:3: draws: 4 is out of range"},
      {ok + "drawz: 300\n", "study.yaml:3: drawz: unknown key"},
      {ok + "uncited: {keys: [hand.effort.wrist_shar]}\n",
       "study.yaml:3: uncited.keys: 'hand.effort.wrist_shar' is not a documented human range"},
      {"kind: ledger\nvalues: []\n", "kind: ledger: this is a ledger file"},
  };
  for (const Case& c : cases) {
    const std::string got = refusal(c.text);
    EXPECT_NE(got.find(c.expect), std::string::npos) << "got: " << got << "\nfor:\n" << c.text;
    EXPECT_NE(got.find("(allowed: "), std::string::npos) << got;
  }
}

// The ledger's file is checked as strictly (tools/paper/paper_ledger.h).
TEST(Ledger, ABadLedgerIsRefusedNamingFileLineKeyAndTheAllowedValues) {
  const auto refusal = [](const std::string& text) {
    return Refusal(::testing::TempDir() + "/vfsim_ledger_bad/ledger.yaml", text, ReadLedger);
  };
  const std::string head = "kind: ledger\nvalues:\n";
  EXPECT_EQ(refusal(head + "  - {key: a.b, class: ours, source: why}\n"), "(accepted)");
  struct Case {
    std::string text, expect;
  } cases[] = {
      {head + "  - {key: a.b, class: fitted, source: why}\n", "ledger.yaml:3: values[0].class: "},
      {head + "  - {key: a.b, class: ours}\n", "values[0].source"},
      {head + "  - {key: a.b, class: ours, source: why}\n  - {key: a.b, class: stated, source: why}\n",
       "ledger.yaml:4: values[1].key: 'a.b' has an entry already"},
      {head + "  - {key: a.b, class: ours, source: why, predicted_cell_in_view: true}\n",
       "values[0].predicted_cell_in_view: true for a value that is not chosen"},
      {head + "  - {key: a.b, class: ours, sauce: why}\n", "values[0].sauce: unknown key"},
  };
  for (const Case& c : cases) {
    const std::string got = refusal(c.text);
    EXPECT_NE(got.find(c.expect), std::string::npos) << "got: " << got << "\nfor:\n" << c.text;
    EXPECT_NE(got.find("(allowed: "), std::string::npos) << got;
  }
}

// Two shards of a small study, then one run with resume that runs nothing
// new and writes people.csv: the same people, cells and keeps as the study
// run at once; the report reads it, and calls it stale once an input differs.
TEST(Posterior, TwoShardsGatheredAreTheStudyRunAtOnceAndAStaleOneIsSaidSo) {
  PosteriorStudy study = ReadPosteriorStudy(kDir + "/posterior.yaml");
  study.draws = 8;
  study.uncited.clear();  // the documented ranges only
  const std::string base = ::testing::TempDir() + "/vfsim_posterior";
  fs::remove_all(base);
  std::ostringstream log;
  const std::vector<Person> once = RunPosterior(kDir, study, 2, base + "/once", false, {}, false, nullptr, log);
  ASSERT_EQ(once.size(), 8u);
  EXPECT_TRUE(RunPosterior(kDir, study, 2, base + "/sharded", true, Shard{0, 2}, false, nullptr, log).empty());
  EXPECT_FALSE(fs::exists(base + "/sharded/people.csv")) << "a shard writes no people.csv";
  EXPECT_TRUE(RunPosterior(kDir, study, 2, base + "/sharded", true, Shard{1, 2}, false, nullptr, log).empty());
  const std::vector<Person> gathered = RunPosterior(kDir, study, 2, base + "/sharded", true, {}, false, nullptr, log);
  ASSERT_EQ(gathered.size(), once.size());
  for (std::size_t i = 0; i < once.size(); ++i) {
    EXPECT_EQ(gathered[i].values, once[i].values) << i;
    EXPECT_EQ(gathered[i].cells, once[i].cells) << i;
    EXPECT_EQ(gathered[i].kept, once[i].kept) << i;
    EXPECT_EQ(once[i].cells.size(), PosteriorCells().size()) << "every row ran for person " << i;
  }
  std::string inputs, made_by;
  const std::vector<Person> read = ReadPeople(base + "/once/people.csv", &inputs, &made_by);
  ASSERT_EQ(read.size(), once.size());
  EXPECT_EQ(inputs, PosteriorInputsHash(kDir));
  for (std::size_t i = 0; i < once.size(); ++i) {
    EXPECT_EQ(read[i].kept, once[i].kept);
    for (const auto& [cell, v] : once[i].cells) EXPECT_NEAR(read[i].cells.at(cell), v, 1e-12 * std::abs(v)) << cell;
  }
  std::ostringstream fresh;
  WritePosterior(fresh, kDir, Paper(), base + "/once/people.csv");
  EXPECT_EQ(fresh.str().find("Stale"), std::string::npos);
  EXPECT_EQ(fresh.str().find("Made by another build"), std::string::npos) << "made by this build";
  EXPECT_NE(fresh.str().find("people kept"), std::string::npos);
  // The same people.csv with another inputs line: said to be stale.
  std::ifstream in(base + "/once/people.csv");
  std::stringstream text;
  text << in.rdbuf();
  std::string changed = text.str();
  changed.replace(changed.find("# inputs ") + 9, 4, "0000");
  std::ofstream(base + "/stale.csv") << changed;
  std::ostringstream stale;
  WritePosterior(stale, kDir, Paper(), base + "/stale.csv");
  EXPECT_NE(stale.str().find("**Stale:**"), std::string::npos);
}

// Every number a document quotes of the results comes from the results
// (issue 32): the hand-written documents of the paper quote no ratio to the
// paper's cells (two decimals and a ×, as REPORT.md writes them) and no count
// of cells or findings; REPORT.md is generated, and HISTORY.md is the dated
// record of fits that no longer stand, exempt by saying so at its top.
// The two ways REPORT.md writes a result, found by hand (std::regex under
// GCC 12's -O1 sanitizer build trips -Wmaybe-uninitialized inside <regex>):
// a ratio with two or more decimals and a "×" ("0.51×"), and a count of
// cells, findings or people ("3 of 8 predicted").
bool QuotesARatio(const std::string& line) {
  const std::string times = "×";
  for (std::size_t at = line.find(times); at != std::string::npos; at = line.find(times, at + 1)) {
    std::size_t i = at;
    if (i > 0 && line[i - 1] == ' ') --i;
    std::size_t decimals = 0;
    while (i > 0 && std::isdigit(static_cast<unsigned char>(line[i - 1]))) --i, ++decimals;
    if (decimals >= 2 && i > 1 && line[i - 1] == '.' && std::isdigit(static_cast<unsigned char>(line[i - 2]))) return true;
  }
  return false;
}
bool QuotesACount(const std::string& line) {
  for (std::size_t at = line.find(" of "); at != std::string::npos; at = line.find(" of ", at + 1)) {
    if (at == 0 || !std::isdigit(static_cast<unsigned char>(line[at - 1]))) continue;
    std::size_t i = at + 4;
    if (line.compare(i, 4, "the ") == 0) i += 4;
    const std::size_t digits = i;
    while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
    if (i == digits || i >= line.size() || line[i] != ' ') continue;
    for (const char* what : {"predicted", "findings", "cells", "None", "evidence", "people"})
      if (line.compare(i + 1, std::strlen(what), what) == 0) return true;
  }
  return false;
}

TEST(PaperDocs, QuoteNoResultOfTheReproductionButInTheDatedHistory) {
  for (const char* doc : {"README.md", "DISCUSSION.md"}) {
    std::ifstream in(kDir + "/" + doc);
    ASSERT_TRUE(in) << doc;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      EXPECT_FALSE(QuotesARatio(line)) << doc << ":" << n << " quotes a ratio of the results: " << line;
      EXPECT_FALSE(QuotesACount(line)) << doc << ":" << n << " quotes a count of the results: " << line;
    }
  }
  std::ifstream history(kDir + "/HISTORY.md");
  std::stringstream text;
  text << history.rdbuf();
  EXPECT_NE(text.str().find("A dated record, not results."), std::string::npos) << "HISTORY.md must say what it is";
  // And the check can fail: REPORT.md's own ways of writing a cell are caught,
  // a unit factor or a threshold is not.
  EXPECT_TRUE(QuotesARatio("Table I's None row 0.51× / 2.03×"));
  EXPECT_TRUE(QuotesARatio("a floor about 1.62 ×"));
  EXPECT_FALSE(QuotesARatio("the error term weighs 1000× more, within 1.5× across k_d"));
  EXPECT_TRUE(QuotesACount("**3 of 8 predicted cells within 2×**"));
  EXPECT_TRUE(QuotesACount("13 of the 24 findings that are evidence hold"));
  EXPECT_FALSE(QuotesACount("one of the three laws"));
}

}  // namespace
}  // namespace vfsim
