// The pieces of a sweep that a user's hours depend on: checksums against the
// standard's own test vectors, ranges, random designs and shards.
#include <gtest/gtest.h>

#include "controller/number_format.h"

#include <set>

#include "tools/scenario/sha256.h"
#include "tools/experiment/csv.h"
#include "tools/experiment/parallel.h"
#include "tools/experiment/sweep.h"

namespace vfsim {
namespace {

// FIPS 180-4's examples (NIST CSRC, "SHA256.pdf") and the empty message.
TEST(Sha256, MatchesTheStandardsTestVectors) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // 55 and 56 bytes: the padding's two cases (one block, two blocks).
  EXPECT_NE(Sha256Hex(std::string(55, 'x')), Sha256Hex(std::string(56, 'x')));
}

TEST(Sweep, RangesGiveTheValuesAUserMeans) {
  EXPECT_EQ(ParseVary("control.k_d=0:0.1:0.9").values,
            (std::vector<std::string>{"0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9"}));
  EXPECT_EQ(ParseVary("control.k_d=1:-0.5:0").values, (std::vector<std::string>{"1", "0.5", "0"}));
  EXPECT_EQ(ParseVary("control.k_d=0:0.4:1").values, (std::vector<std::string>{"0", "0.4", "0.8"}));  // last not reached
  EXPECT_EQ(ParseVary("control.k_d=linspace(0,1,5)").values,
            (std::vector<std::string>{"0", "0.25", "0.5", "0.75", "1"}));
  // Lists stay lists, with brackets and colons inside values.
  EXPECT_EQ(ParseVary("target.p_mm=[1,2,3],[4,5,6]").values, (std::vector<std::string>{"[1,2,3]", "[4,5,6]"}));
  EXPECT_EQ(ParseVary("robot.tool=a:b:c").values, (std::vector<std::string>{"a:b:c"}));
  EXPECT_THROW(ParseVary("control.k_d=0:-0.1:1"), InputError);  // steps away from last
  EXPECT_THROW(ParseVary("control.k_d=linspace(0,1,1)"), InputError);
  EXPECT_THROW(ParseVary("control.k_d=0,0"), InputError);
  EXPECT_THROW(ParseVary("seed=1,x"), InputError);
}

TEST(Sweep, VariedSeedsAreTheTrialsInOneColumn) {
  SweepSpec spec;
  spec.varies = {ParseVary("control.k_d=0.3,0.9"), ParseVary("seed=7,2")};
  EXPECT_EQ(SweepColumns(spec), (std::vector<std::string>{"control.k_d"}));
  const std::vector<SweepPoint> p = ExpandSweep(spec, 1);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].dir_name, "control.k_d=0.3__seed=7");
  EXPECT_EQ(p[1].seed, 2u);
  EXPECT_EQ(p[3].dir_name, "control.k_d=0.9__seed=2");
  spec.trials = 2;
  EXPECT_THROW(ExpandSweep(spec, 1), InputError);
}

// Two values a folder name cannot tell apart ("a b" and "a_b" are both a_b)
// would write one point over the other: refused before anything runs.
TEST(Sweep, ValuesThatWouldShareAFolderAreRefused) {
  SweepSpec spec;
  spec.varies = {ParseVary("robot.tool=a b,a_b")};
  EXPECT_THROW(ExpandSweep(spec, 1), InputError);
  spec.varies = {ParseVary("robot.tool=a,b")};
  EXPECT_EQ(ExpandSweep(spec, 1).size(), 2u);
}

// A Latin hypercube: in every dimension each of the N strata holds one point.
TEST(Sweep, ALatinHypercubeUsesEveryStratumOnceInEveryDimension) {
  Design d;
  d.samples = 50;
  d.bounds = {{"a", -1, 1}, {"b", 10, 20}, {"c", 0, 1e-3}};
  const std::vector<std::vector<std::string>> s = SampleDesign(d);
  ASSERT_EQ(s.size(), 50u);
  for (std::size_t k = 0; k < d.bounds.size(); ++k) {
    std::set<int> strata;
    for (const auto& point : s) {
      const double u = (std::stod(point[k]) - d.bounds[k].low) / (d.bounds[k].high - d.bounds[k].low);
      ASSERT_GE(u, 0);
      ASSERT_LT(u, 1);
      strata.insert(static_cast<int>(u * 50));
    }
    EXPECT_EQ(strata.size(), 50u) << d.bounds[k].key;
  }
  EXPECT_EQ(SampleDesign(d), s);  // seeded: the same points again
  d.seed = 2;
  EXPECT_NE(SampleDesign(d), s);
}

// A program's derived overrides (a study of people: a run as long as the
// person's pace makes the script) follow each sample's own values.
TEST(Sweep, DerivedOverridesFollowEachPointsValues) {
  SweepSpec spec;
  spec.design.samples = 8;
  spec.design.bounds = {{"hand.stiffness_N_per_m", 100, 1000}, {"hand.pace", 0.7, 1.4}};
  spec.derive = [](const SweepPoint& p) {
    return std::vector<Override>{{"(test)", "duration_s=" + ShortestDecimal(26 / std::stod(p.values.back()))}};
  };
  const std::vector<SweepPoint> points = ExpandSweep(spec, 1);
  ASSERT_EQ(points.size(), 8u);
  for (const SweepPoint& p : points) {
    const double pace = std::stod(p.values[1]);
    // The derived one comes after the sample's values and before the seed.
    ASSERT_GE(p.overrides.size(), 4u);
    const std::string& derived = p.overrides[p.overrides.size() - 2].assignment;
    EXPECT_EQ(derived, "duration_s=" + ShortestDecimal(26 / pace));
    EXPECT_EQ(p.overrides.back().assignment, "seed=1");
  }
}

TEST(Sweep, ShardsAreKOfNAndBadOnesAreRefused) {
  EXPECT_EQ(ParseShard("2/5").index, 2);
  EXPECT_EQ(ParseShard("2/5").count, 5);
  for (const char* bad : {"5/5", "-1/3", "1/0", "1", "1/2/3", "a/b", "1/2 "}) EXPECT_THROW(ParseShard(bad), InputError) << bad;
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// A point that throws does not terminate the program: no further work is
// handed out, the running calls finish, and the first exception comes back
// to the caller after the threads have joined.
TEST(ParallelFor, AWorkThatThrowsSurfacesItsExceptionAfterTheJoin) {
  for (int jobs : {1, 2}) {
    std::atomic<int> ran{0};
    try {
      ParallelFor(1000, jobs, nullptr, [&](std::size_t i) {
        ++ran;
        if (i == 3) throw std::runtime_error("point 3: cannot write summary.json");
      });
      FAIL() << "no exception, jobs " << jobs;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "point 3: cannot write summary.json");
    }
    // One thread stops at the failure exactly (with two, how far the other
    // got before it saw the failure depends on the scheduler).
    if (jobs == 1) {
      EXPECT_EQ(ran.load(), 4);
    }
  }
  // Without a failure every index runs once.
  std::vector<std::atomic<int>> count(100);
  ParallelFor(count.size(), 2, nullptr, [&](std::size_t i) { ++count[i]; });
  for (const auto& c : count) EXPECT_EQ(c.load(), 1);
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted and its
// quotes doubled; sweep.csv's value columns are always quoted.
TEST(Csv, FieldsAreEscapedAsRfc4180Says) {
  EXPECT_EQ(CsvField("servo.bandwidth_hz"), "servo.bandwidth_hz");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvQuoted("[0, 1, 0]"), "\"[0, 1, 0]\"");
  EXPECT_EQ(CsvQuoted("x\"y"), "\"x\"\"y\"");
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// A design's points are folders named by their number in it, however many
// keys it samples (17 keys of values would pass the file system's 255
// characters); their values are the points' own, in sweep.csv's columns.
TEST(Sweep, ADesignsFoldersAreNumberedAndItsValuesKept) {
  SweepSpec spec;
  spec.design.samples = 12;
  for (int k = 0; k < 17; ++k)
    spec.design.bounds.push_back({"hand.impedance.a_rather_long_key_number_" + std::to_string(k), 1, 2});
  const std::vector<SweepPoint> p = ExpandSweep(spec, 1);
  ASSERT_EQ(p.size(), 12u);
  EXPECT_EQ(p[0].dir_name, "sample=00__seed=1");
  EXPECT_EQ(p[11].dir_name, "sample=11__seed=1");
  EXPECT_EQ(p[3].values.size(), 17u);
  EXPECT_EQ(p[3].values, SampleDesign(spec.design)[3]);
}

}  // namespace
}  // namespace vfsim
