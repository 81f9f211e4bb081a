// record.format: npy. ticks.npy is NumPy's documented .npy (format.rst,
// version 1.0) of float64 rows, the column names in ticks.npy.json, and holds
// exactly the numbers ticks.csv holds for the same run. Whole runs; label
// 'fault' (Release speed), beside the other run-level tests.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/tools/test_files.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/run_output.h"

namespace vfsim {
namespace {

namespace fs = std::filesystem;

const char* const kShort = R"(duration_s: 1.5
control: {mode: autonomous}
hand:
  script:
    - stroke: {amplitude_mm: 30, speed_mps: 0.04}
)";

RunOutcome RunInto(const std::string& dir, const std::string& format) {
  const std::string file = WriteTestFile("short.yaml", kShort);
  const Scenario s = LoadScenario(file, "", {"record.format=" + format});
  return RunScenario(s, *s.robot, dir, nullptr, nullptr, nullptr);
}

TEST(TicksNpy, HoldsExactlyTheNumbersOfTicksCsv) {
  const std::string dir = TestDir();
  const RunOutcome csv = RunInto(dir + "/csv", "csv");
  const RunOutcome npy = RunInto(dir + "/npy", "npy");
  ASSERT_TRUE(fs::exists(dir + "/npy/ticks.npy"));
  EXPECT_FALSE(fs::exists(dir + "/npy/ticks.csv"));
  EXPECT_FALSE(fs::exists(dir + "/csv/ticks.npy"));
  const auto a = ReadTicks(dir + "/csv/ticks.csv"), b = ReadTicks(dir + "/npy/ticks.npy");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, column] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    ASSERT_EQ(column.size(), b.at(name).size()) << name;
    ASSERT_EQ(std::memcmp(column.data(), b.at(name).data(), column.size() * sizeof(double)), 0)
        << name << ": not the same doubles";
  }
  EXPECT_EQ(static_cast<long>(a.at("t").size()), npy.result.ticks);
  EXPECT_EQ(a.at("mode").front(), static_cast<double>(ActiveLaw::kAutonomous));
  // The summaries say the same (the format is not a result).
  EXPECT_EQ(Slurp(dir + "/csv/summary.json"), Slurp(dir + "/npy/summary.json"));
}

// The header as NumPy's format.rst gives it: magic, version 1.0, the header's
// length little-endian, a dict literal padded to a multiple of 64 bytes with
// spaces and a newline; then rows x columns doubles and nothing more.
TEST(TicksNpy, IsNumpysVersionOneFormat) {
  const std::string dir = TestDir();
  const RunOutcome run = RunInto(dir + "/npy", "npy");
  const std::string bytes = Slurp(dir + "/npy/ticks.npy");
  ASSERT_GT(bytes.size(), 10u);
  EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  EXPECT_EQ(bytes[6], 1);
  EXPECT_EQ(bytes[7], 0);
  const std::size_t len = static_cast<unsigned char>(bytes[8]) | static_cast<unsigned char>(bytes[9]) << 8;
  EXPECT_EQ((10 + len) % 64, 0u);
  const std::string dict = bytes.substr(10, len);
  EXPECT_EQ(dict.back(), '\n');
  const auto side = nlohmann::json::parse(Slurp(dir + "/npy/ticks.npy.json"));
  const std::vector<std::string> columns = side.at("columns").get<std::vector<std::string>>();
  EXPECT_EQ(columns, TickLayout().names());
  const std::string shape = "'shape': (" + std::to_string(run.result.ticks) + ", " + std::to_string(columns.size()) + ")";
  EXPECT_NE(dict.find(shape), std::string::npos) << dict;
  EXPECT_NE(dict.find("'descr': '<f8'"), std::string::npos);
  EXPECT_NE(dict.find("'fortran_order': False"), std::string::npos);
  EXPECT_EQ(bytes.size(), 10 + len + static_cast<std::size_t>(run.result.ticks) * columns.size() * sizeof(double));
}

TEST(TicksNpy, AnUnknownFormatIsRefusedWithTheAllowedOnes) {
  const std::string file = WriteTestFile("short.yaml", kShort);
  const std::string why = ScenarioRefusal(file, "", {"record.format=parquet"});
  EXPECT_NE(why.find("record.format"), std::string::npos) << why;
  EXPECT_NE(why.find("csv"), std::string::npos) << why;
  EXPECT_NE(why.find("npy"), std::string::npos) << why;
}

TEST(TicksNpy, AFileCutShortOrWithoutItsNamesIsRefusedByName) {
  const std::string dir = TestDir();
  RunInto(dir + "/npy", "npy");
  const std::string path = dir + "/npy/ticks.npy";
  const std::string bytes = Slurp(path);
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() - 8);
  try {
    ReadTicks(path);
    ADD_FAILURE() << "a cut file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fewer rows than its header says"), std::string::npos) << e.what();
  }
  std::string huge = bytes;  // a header that claims more rows than any file holds
  const std::size_t at = huge.find("'shape': (");
  huge.replace(at, huge.find(',', at) - at, "'shape': (999999999999");
  std::ofstream(path, std::ios::binary) << huge;
  try {
    ReadTicks(path);
    ADD_FAILURE() << "a header claiming too many rows was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fewer rows than its header says"), std::string::npos) << e.what();
  }
  fs::remove(path + ".json");
  try {
    ReadTicks(path);
    ADD_FAILURE() << "a file without its names was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ticks.npy.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vfsim
