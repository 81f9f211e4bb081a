// libFuzzer target for the scenario loader: any bytes as a scenario file, and
// the first line also as a --set override. The loader may refuse the input
// with InputError (that is its job); anything else escaping it -- another
// exception, a crash, a sanitizer report, a hang -- is a bug.
// Run by tools/test for a bounded time; crashes found are fixed and their
// inputs kept in tests/fuzz/regressions/.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "tools/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/vfsim_fuzz_" + std::to_string(getpid()) + ".yaml";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string first_line = text.substr(0, text.find('\n'));
  for (const std::vector<std::string>& sets : {std::vector<std::string>{}, std::vector<std::string>{first_line}}) {
    try {
      vfsim::LoadScenario(path, "", sets);
    } catch (const vfsim::InputError&) {
      // refused, with a message: fine
    }
  }
  return 0;
}
