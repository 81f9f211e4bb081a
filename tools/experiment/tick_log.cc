// ticks.csv and ticks.npy: written on a thread of their own, read back by column.
#include "tools/experiment/tick_log.h"

#include "controller/compensation_supervisor.h"
#include "controller/number_format.h"

#include <array>
#include <cmath>
#include <cerrno>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <new>
#include <thread>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <nlohmann/json.hpp>
#include <nlohmann/json.hpp>

#include "tools/scenario/text_file.h"

namespace vfsim {

namespace fs = std::filesystem;

std::string NpyHeader(long rows, int columns) {
  // Magic, version 1.0, the header's length (little-endian), then a Python
  // dict literal padded with spaces and ended by a newline.
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                     std::to_string(columns) + "), }";
  std::string h = std::string("\x93NUMPY\x01\x00", 8);
  const std::size_t len = kNpyHeaderBytes - 10;
  h += static_cast<char>(len & 0xff);
  h += static_cast<char>(len >> 8);
  dict.resize(len - 1, ' ');
  return h + dict + "\n";
}

std::string TicksFileName(const std::string& record_format) {
  return record_format == "npy" ? "ticks.npy" : "ticks.csv";
}

std::string FindTicks(const std::string& run_dir) {
  for (const char* name : {"ticks.csv", "ticks.npy"})
    if (fs::exists(fs::path(run_dir) / name)) return (fs::path(run_dir) / name).string();
  return "";
}

namespace {

bool EndsWithNpy(const std::string& path) { return path.size() > 4 && path.compare(path.size() - 4, 4, ".npy") == 0; }

}  // namespace

// The file, the thread that formats and writes the rows, and the queue of
// blocks between the loop and it. Blocks are recycled: after the first few, a
// run allocates nothing per row.
class TickLog::Writer {
 public:
  Writer(const std::string& path, const TickLayout& layout, bool npy)
      : columns_(static_cast<std::size_t>(layout.count())), npy_(npy) {
    errno = 0;
    file_ = std::fopen(path.c_str(), "wb");
    if (!file_) CannotWrite(path);
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
    if (npy_) std::fwrite(NpyHeader(0, layout.count()).data(), 1, kNpyHeaderBytes, file_);
    else std::fputs(layout.header().c_str(), file_);
    filling_ = NewBlock();
    thread_ = std::thread([this] { Loop(); });
  }
  ~Writer() { Finish(); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // The next row's `columns` values, to be filled now; `law` names its mode.
  double* NextRow(ActiveLaw law) {
    if (filling_.laws.size() == static_cast<std::size_t>(kBlockRows)) Hand();
    filling_.laws.push_back(law);
    filling_.values.resize(filling_.values.size() + columns_);
    return filling_.values.data() + filling_.values.size() - columns_;
  }

  // Writes every row handed over, stops the thread, completes ticks.npy's
  // header and closes the file: the errno of the first failure, 0 if none.
  int Finish() {
    if (!file_) return write_errno_;  // finished before
    Hand();
    {
      std::lock_guard<std::mutex> lock(mu_);
      closing_ = true;
    }
    cv_.notify_all();
    thread_.join();
    std::FILE* f = std::exchange(file_, nullptr);
    errno = 0;
    if (npy_ && !(std::fseek(f, 0, SEEK_SET) == 0 &&
                  std::fwrite(NpyHeader(rows_, static_cast<int>(columns_)).data(), 1, kNpyHeaderBytes, f) ==
                      kNpyHeaderBytes) &&
        !write_errno_)
      write_errno_ = errno ? errno : EIO;
    if (std::ferror(f) != 0 && !write_errno_) write_errno_ = EIO;
    errno = 0;
    if (std::fclose(f) != 0 && !write_errno_) write_errno_ = errno ? errno : EIO;
    return write_errno_;
  }

 private:
  struct Block {
    std::vector<double> values;  // rows of columns_ values
    std::vector<ActiveLaw> laws;
  };
  static constexpr std::size_t kMaxQueued = 16;  // blocks; beyond, the loop waits for the disk

  Block NewBlock() {
    Block b;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (!spare_.empty()) b = std::move(spare_.back()), spare_.pop_back();
    }
    b.values.clear();
    b.laws.clear();
    b.values.reserve(columns_ * kBlockRows);
    b.laws.reserve(kBlockRows);
    return b;
  }

  // Queues the block being filled (if it has rows) and starts another.
  void Hand() {
    if (filling_.laws.empty()) return;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return queue_.size() < kMaxQueued; });
      queue_.push_back(std::move(filling_));
    }
    cv_.notify_all();
    filling_ = NewBlock();
  }

  void Loop() {
    for (;;) {
      Block b;
      {
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait(lock, [&] { return closing_ || !queue_.empty(); });
        if (queue_.empty()) return;  // closing, and all written
        b = std::move(queue_.front());
        queue_.pop_front();
      }
      cv_.notify_all();  // room in the queue
      try {
        Write(b);
      } catch (const std::bad_alloc&) {  // the text buffer: the rows are lost, and Close says so
        if (!write_errno_) write_errno_ = ENOMEM;
      }
      std::lock_guard<std::mutex> lock(mu_);
      spare_.push_back(std::move(b));
    }
  }

  void Write(const Block& b) {
    const std::size_t rows = b.laws.size();
    rows_ += static_cast<long>(rows);
    errno = 0;
    if (npy_) {  // the rows as they are in memory: the same doubles, no formatting
      if (std::fwrite(b.values.data(), sizeof(double), b.values.size(), file_) != b.values.size() && !write_errno_)
        write_errno_ = errno ? errno : EIO;
      return;
    }
    // Each value as the shortest text that reads back as the same double (at
    // most 24 characters; the mode by name): ticks.csv holds the run's
    // numbers exactly. The buffer holds any block.
    text_.resize(rows * (columns_ * 26 + 32));
    char* p = text_.data();
    char* const last = p + text_.size();
    for (std::size_t r = 0; r < rows; ++r) {
      const double* v = b.values.data() + r * columns_;
      p = RoundTripTo(p, last, v[0]);
      *p++ = ',';
      for (const char* m = ToString(b.laws[r]); *m;) *p++ = *m++;
      for (std::size_t c = 2; c < columns_; ++c) {
        *p++ = ',';
        p = RoundTripTo(p, last, v[c]);
      }
      *p++ = '\n';
    }
    const std::size_t n = static_cast<std::size_t>(p - text_.data());
    if (std::fwrite(text_.data(), 1, n, file_) != n && !write_errno_) write_errno_ = errno ? errno : EIO;
  }

  std::size_t columns_;
  bool npy_;
  std::FILE* file_ = nullptr;
  Block filling_;  // the loop's
  // The thread's:
  std::vector<char> text_;
  long rows_ = 0;
  int write_errno_ = 0;  // errno of the first write that failed
  // Shared, under mu_:
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Block> queue_;
  std::vector<Block> spare_;
  bool closing_ = false;
  std::thread thread_;
};

TickLog::TickLog(const std::string& path, const std::vector<std::string>& joints) : path_(path), layout_(joints) {
  if (path.empty()) return;
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "ticks.npy is written as '<f8', the machine's doubles");
  const bool npy = EndsWithNpy(path);
  if (npy) {  // the columns' names beside it, as ticks.csv's header says them
    nlohmann::ordered_json modes = nlohmann::ordered_json::object();  // the mode column's values, by ActiveLaw's names
    for (const EnumName<ActiveLaw>& e : kActiveLawNames) modes[e.name] = static_cast<int>(e.value);
    nlohmann::ordered_json side = {{"format", "vfsim ticks.npy v1"}, {"columns", layout_.names()}, {"mode", modes}};
    WriteTextFile(path + ".json", side.dump(2) + "\n");
  }
  writer_ = std::make_unique<Writer>(path, layout_, npy);
}

TickLog::~TickLog() = default;  // the writer writes what it was handed, and closes

void TickLog::Close() {
  if (!writer_) return;
  const int error = writer_->Finish();
  writer_.reset();
  if (error) {
    errno = error;  // why the first write failed
    CannotWrite(path_);
  }
}

void TickLog::OnTick(const TickRecord& r) {
  metrics_.Add(r);
  if (writer_) layout_.Values(r, writer_->NextRow(r.control.law));
}

namespace {

// ticks.npy as ReadTicks returns it: the header checked against what
// TickLog writes (float64, C order, two dimensions), the names from the
// sidecar.
std::map<std::string, std::vector<double>> ReadNpyTicks(const std::string& path) {
  const auto bad = [&](const std::string& why) { return std::runtime_error(path + ": " + why); };
  std::ifstream side(path + ".json");
  if (!side) throw bad("no " + fs::path(path).filename().string() + ".json beside it (the column names)");
  std::vector<std::string> names;
  try {
    names = nlohmann::json::parse(side).at("columns").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("its .json: ") + e.what());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw bad("cannot read (was the run recorded with record.ticks?)");
  char pre[10];
  if (!in.read(pre, 10) || std::string(pre, 6) != "\x93NUMPY" || pre[6] != 1)
    throw bad("not a version 1 .npy file");
  const std::size_t len = static_cast<unsigned char>(pre[8]) | static_cast<unsigned char>(pre[9]) << 8;
  std::string dict(len, '\0');
  if (!in.read(dict.data(), static_cast<std::streamsize>(len))) throw bad("its header is cut short");
  const std::size_t at = dict.find("'shape': (");
  long rows = -1, cols = -1;
  if (dict.find("'descr': '<f8'") == std::string::npos || dict.find("'fortran_order': False") == std::string::npos ||
      at == std::string::npos || std::sscanf(dict.c_str() + at, "'shape': (%ld, %ld)", &rows, &cols) != 2)
    throw bad("not float64 rows in C order (allowed: what record.format: npy writes)");
  if (cols != static_cast<long>(names.size()))
    throw bad(std::to_string(cols) + " columns, its .json names " + std::to_string(names.size()));
  const std::uintmax_t data_bytes = fs::file_size(path) - 10 - len;
  if (rows < 0 || cols <= 0 || static_cast<std::uintmax_t>(rows) > data_bytes / (8 * static_cast<std::uintmax_t>(cols)))
    throw bad("fewer rows than its header says");
  std::vector<double> data(static_cast<std::size_t>(rows * cols));
  if (!in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(double))))
    throw bad("fewer rows than its header says");
  std::map<std::string, std::vector<double>> out;
  for (long c = 0; c < cols; ++c) {
    std::vector<double>& v = out[names[static_cast<std::size_t>(c)]];
    v.reserve(static_cast<std::size_t>(rows));
    for (long r = 0; r < rows; ++r) v.push_back(data[static_cast<std::size_t>(r * cols + c)]);
  }
  return out;
}

}  // namespace

std::map<std::string, std::vector<double>> ReadTicks(const std::string& path) {
  if (EndsWithNpy(path)) return ReadNpyTicks(path);
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read (was the run recorded with record.ticks?)");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    for (std::string n; std::getline(ss, n, ',');) names.push_back(n);
  }
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::size_t start = 0;
    for (const std::string& n : names) {
      const std::size_t end = std::min(line.find(',', start), line.size());
      char* stop = nullptr;
      const std::string cell = line.substr(start, end - start);
      double v = std::strtod(cell.c_str(), &stop);
      if (!(stop && *stop == '\0' && !cell.empty())) v = NAN;
      if (n == "mode")  // by name in ticks.csv: as its ActiveLaw number
        for (ActiveLaw law : {ActiveLaw::kNone, ActiveLaw::kManual, ActiveLaw::kAutonomous})
          if (cell == ToString(law)) v = static_cast<double>(law);
      cols[n].push_back(v);
      start = end + 1;
    }
  }
  return cols;
}

}  // namespace vfsim
