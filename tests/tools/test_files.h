// Files a test writes, in a fresh folder of the running test's own: ctest
// runs each test as its own process, two at a time, and two tests may write
// files of the same name (a shared folder would be cleared under another).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tools/scenario/scenario.h"

namespace vfsim {

// TempDir/vfsim_<suite>.<test>, emptied the first time a test asks for it.
inline std::string TestDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string d = ::testing::TempDir() + "/vfsim_" + info->test_suite_name() + "." + info->name();
  static std::string made;
  if (made != d) {
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    made = d;
  }
  return d;
}

// Writes text to TestDir()/name; returns the path.
inline std::string WriteTestFile(const std::string& name, const std::string& text) {
  const std::string path = TestDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A file's bytes ("" if it cannot be read).
inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The message LoadScenario refuses the file with ("" if it loads).
inline std::string ScenarioRefusal(const std::string& file, const std::string& name = "",
                                   const std::vector<std::string>& sets = {}) {
  try {
    LoadScenario(file, name, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vfsim
