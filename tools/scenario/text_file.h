// Writing the files vfsim leaves behind, and saying so when it cannot: a
// full disk or a file-size limit is an OutputError naming the file (the CLI
// exits 1 with it), never a silently short file.
#pragma once

#include <stdexcept>
#include <string>

namespace vfsim {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "path: cannot write (reason)" from errno.
[[noreturn]] void CannotWrite(const std::string& path);

// Writes text to path whole (created or replaced), checked through the close.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace vfsim
