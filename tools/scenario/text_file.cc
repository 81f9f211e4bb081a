// Checked file writing.
#include "tools/scenario/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace vfsim {

void CannotWrite(const std::string& path) {
  const int e = errno;
  throw OutputError(path + ": cannot write" + (e ? std::string(" (") + std::strerror(e) + ")" : std::string()));
}

void WriteTextFile(const std::string& path, const std::string& text) {
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) CannotWrite(path);
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    if (!written) errno = write_errno;
    CannotWrite(path);
  }
}

}  // namespace vfsim
