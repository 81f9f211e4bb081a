// input.csv, written a physics step at a time.
#include "tools/experiment/input_log.h"

#include <cerrno>
#include <utility>

#include "controller/number_format.h"
#include "tools/scenario/input_csv.h"
#include "tools/scenario/text_file.h"

namespace vfsim {

InputLog::InputLog(HandInput* source, const std::string& csv_path, double dt, CompensationMode mode)
    : source_(source), path_(csv_path), dt_(dt), mode_(mode), line_(8 * 26 + 32) {
  if (path_.empty()) return;
  errno = 0;
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) CannotWrite(path_);
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
  std::fprintf(file_, "%s\n%s\n", kInputCsvVersionLine, kInputCsvHeader);
}

InputLog::~InputLog() {
  if (file_) std::fclose(file_);
}

void InputLog::Applied(long step, const Vec6& w) {
  ++rows_;
  if (!file_) return;
  char* const first = line_.data();
  char* const last = first + line_.size();
  char* p = RoundTripTo(first, last, static_cast<double>(step));
  *p++ = ',';
  p = RoundTripTo(p, last, static_cast<double>(step) * dt_);
  for (int i = 0; i < 6; ++i) {
    *p++ = ',';
    p = RoundTripTo(p, last, w[i]);
  }
  *p++ = ',';
  for (const char* m = ToString(mode_); *m;) *p++ = *m++;
  *p++ = '\n';
  const std::size_t n = static_cast<std::size_t>(p - first);
  if (std::fwrite(first, 1, n, file_) != n) failed_ = true;
}

void InputLog::Close() {
  if (!file_) return;
  std::FILE* f = std::exchange(file_, nullptr);
  const bool failed = failed_ || std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) CannotWrite(path_);
}

}  // namespace vfsim
