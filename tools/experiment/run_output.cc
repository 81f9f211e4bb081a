// ticks.csv and summary.json.
#include "tools/experiment/run_output.h"

#include "controller/compensation_supervisor.h"
#include "controller/units.h"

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
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "tools/scenario/build_info.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/text_file.h"

namespace vfsim {

namespace fs = std::filesystem;

void RunMetrics::Add(const TickRecord& r) {
  const double pos_mm = r.error.pos_m * 1e3;
  const double ori_deg = RadToDeg(r.error.ori_rad);
  if (ticks == 0) first_pos_mm = pos_mm, first_tcp_B = r.tcp_B.p_B;
  max_travel_mm = std::max(max_travel_mm, (r.tcp_B.p_B - first_tcp_B).norm() * 1e3);
  if (t_half_pos_s < 0 && ticks > 0 && first_pos_mm > 0 && pos_mm <= 0.5 * first_pos_mm) t_half_pos_s = r.t_s;
  last_pos_mm = pos_mm;
  ++ticks;
  sum_pos_mm += pos_mm;
  sum_ori_deg += ori_deg;
  max_pos_mm = std::max(max_pos_mm, pos_mm);
  max_ori_deg = std::max(max_ori_deg, ori_deg);
  max_hand_force_N = std::max(max_hand_force_N, r.hand_wrench_B.head<3>().norm());
  max_hand_torque_Nm = std::max(max_hand_torque_Nm, r.hand_wrench_B.tail<3>().norm());
  const double true_pos_mm = r.error_true.pos_m * 1e3, true_ori_deg = RadToDeg(r.error_true.ori_rad);
  sum_true_pos_mm += true_pos_mm;
  sum_true_ori_deg += true_ori_deg;
  max_true_pos_mm = std::max(max_true_pos_mm, true_pos_mm);
  max_true_ori_deg = std::max(max_true_ori_deg, true_ori_deg);
}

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

std::string RunNote(const RunResult& r, const LoopConfig& loop) {
  const SafetyRecord& sf = r.safety;
  std::string note;
  if (sf.fixture_violation.count > 0)
    note += ", FIXTURE BOUND EXCEEDED (from t = " + Fixed(sf.fixture_violation.first_s, 3) + " s, " +
            std::to_string(sf.fixture_violation.count) + " ticks, peak " + Fixed(sf.peak_violation_pos_m * 1e3, 3) +
            " mm / " + Fixed(RadToDeg(sf.peak_violation_ori_rad), 3) + " deg; bound " +
            Significant(loop.bound_pos_m * 1e3) + " mm / " + Significant(RadToDeg(loop.bound_ori_rad)) + " deg)";
  if (sf.law_error_mismatch.count > 0)
    note += ", LAW ERROR MISMATCH (the law's own error differs from the measured one on " +
            std::to_string(sf.law_error_mismatch.count) + " of " + std::to_string(sf.law_error_reported_ticks) +
            " ticks, from t = " + Fixed(sf.law_error_mismatch.first_s, 3) + " s, by up to " +
            Fixed(sf.max_law_error_gap_pos_m * 1e3, 3) + " mm / " + Fixed(RadToDeg(sf.max_law_error_gap_ori_rad), 3) +
            " deg)";
  if (sf.net_limited.count > 0)
    note += ", LIMITED BY THE SAFETY NET (the law commanded beyond the twist limits on " +
            std::to_string(sf.net_limited.count) + " ticks, from t = " + Fixed(sf.net_limited.first_s, 3) + " s)";
  if (r.status == RunStatus::kCompleted && !r.hand_script_finished()) {
    if (r.hand_script_stalled())
      note += ", HAND SCRIPT STALLED at " + Fixed(r.hand_script_s, 1) + " of " + Fixed(r.hand_script_length_s, 1) +
              " s (its clock waits while the tool lags the hand)";
    if (r.duration_shorter_than_script())
      note += ", duration_s " + Significant(r.sim_time_s) + " s is shorter than the hand script (" +
              Fixed(r.hand_script_length_s, 1) + " s)";
  }
  if (sf.ring.rings)
    note += ", RINGING (" + Fixed(sf.ring.hf_rms_linear_mps * 1e3, 2) + " mm/s, " +
            Fixed(sf.ring.hf_rms_angular_radps, 4) + " rad/s rms above " + Significant(loop.ring.cutoff_hz) +
            " Hz, near " + Fixed(sf.ring.frequency_hz, 0) + " Hz, in " + std::to_string(sf.ring.ringing_windows) +
            " of " + std::to_string(sf.ring.windows) + " windows; limit " + Significant(loop.ring.linear_mps * 1e3) +
            " mm/s, " + Significant(loop.ring.angular_radps) + " rad/s)";
  if (const ChatterRecord& c = sf.ring.chatter; c.windows > 0)
    note += ", CHATTER (" + std::to_string(c.windows) + " of " + std::to_string(sf.ring.windows) +
            " windows with more above " + Significant(loop.ring.cutoff_hz) + " Hz than " +
            Significant(loop.ring.chatter_share) + " of the command; the worst at t = " + Fixed(c.t_s, 1) + " s: " +
            (c.angular ? Fixed(c.hf_rms, 4) + " rad/s on " + Fixed(c.command_rms, 4) + " rad/s"
                       : Fixed(c.hf_rms * 1e3, 2) + " mm/s on " + Fixed(c.command_rms * 1e3, 2) + " mm/s") +
            ", near " + Fixed(c.frequency_hz, 0) + " Hz)";
  return note;
}

std::string SummaryJson(const Scenario& s, const RobotModel& robot, const RunResult& result, const RunMetrics& m) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["vfsim_version"] = VFSIM_VERSION;
  const auto file_name = [](const std::string& path) {
    return path.empty() ? ordered_json(nullptr) : ordered_json(std::filesystem::path(path).filename().string());
  };
  j["provenance"] = {{"git_commit", GitCommit()},
                     {"scenario_sha256", s.provenance.scenario_sha256},
                     {"model", file_name(s.model_path)},
                     {"model_sha256", s.provenance.model_sha256},
                     {"tool", file_name(s.tool_path)},
                     {"tool_sha256", s.tool_path.empty() ? ordered_json(nullptr) : ordered_json(s.provenance.tool_sha256)}};
  j["scenario"] = s.name;
  j["seed"] = s.seed;
  j["status"] = ToString(result.status);
  {  // RunFlags: what keeps the run from being clean, each a count (details under "safety")
    ordered_json flags = ordered_json::object();
    const std::vector<long> counts = FlagCounts(result);
    for (std::size_t i = 0; i < counts.size(); ++i) flags[RunFlags()[i].key] = counts[i];
    j["flags"] = flags;
  }
  if (result.status == RunStatus::kCompleted) {
    j["fault"] = nullptr;
  } else {
    j["fault"] = {{"kind", ToString(result.fault)}, {"detail", result.fault_detail}, {"t_s", result.fault_time_s}};
    if (result.stop_final_joint_speed_radps >= 0)
      j["fault"]["stop"] = {{"hold_s", s.loop.fault_stop_s},
                            {"max_joint_speed_radps", result.stop_max_joint_speed_radps},
                            {"final_joint_speed_radps", result.stop_final_joint_speed_radps}};
  }
  j["interrupted"] = result.status == RunStatus::kInterrupted;
  j["duration_s"] = s.duration_s;
  j["command_delay_steps"] = s.loop.command_delay_steps;
  j["sim_time_s"] = result.sim_time_s;
  j["ticks"] = result.ticks;
  j["steps"] = result.steps;
  j["metrics"] = {{"err_pos_mm", {{"mean", m.mean_pos_mm()}, {"max", m.max_pos_mm}}},
                  {"err_ori_deg", {{"mean", m.mean_ori_deg()}, {"max", m.max_ori_deg}}},
                  {"err_pos_first_mm", m.first_pos_mm},
                  {"err_pos_last_mm", m.last_pos_mm},
                  {"t_half_pos_s", m.t_half_pos_s},
                  {"hand_force_max_N", m.max_hand_force_N},
                  {"hand_torque_max_Nm", m.max_hand_torque_Nm},
                  {"tcp_travel_max_mm", m.max_travel_mm},
                  {"hand_script_s", result.hand_script_s},
                  {"hand_script_length_s", result.hand_script_length_s}};
  const SafetyRecord& sf = result.safety;
  const auto event = [](long ticks, double first) {
    return ordered_json{{"ticks", ticks}, {"first_t_s", first}};
  };
  ordered_json contacts = ordered_json::array();
  for (std::size_t i = 0; i < sf.boundaries.size(); ++i) {
    const SafetyRecord::BoundaryContact& c = sf.boundaries[i];
    const BoundarySpec& b = s.fixture.boundaries()[i].spec();
    contacts.push_back({{"shape", ToString(b.shape)},
                        {"side", ToString(b.side)},
                        {"contact_ticks", c.ticks},
                        {"first_contact_t_s", c.first_t_s},
                        {"deepest_mm", c.deepest_m * 1e3},
                        {"closest_mm", std::isfinite(c.closest_m) ? ordered_json(c.closest_m * 1e3) : ordered_json(nullptr)}});
  }
  j["safety"] = {
      {"twist_limited", event(sf.twist_limited.count, sf.twist_limited.first_s)},
      {"joint_speed_limited", event(sf.speed_limited.count, sf.speed_limited.first_s)},
      {"limited_ticks", sf.limited_ticks},
      {"joint_limit", event(sf.joint_limit.count, sf.joint_limit.first_s)},
      {"joint_limit_first_joint", sf.first_limit_joint < 0 ? ordered_json(nullptr)
                                                           : ordered_json(robot.names().joints[sf.first_limit_joint])},
      {"near_singular", event(sf.near_singular.count, sf.near_singular.first_s)},
      {"min_jacobian_sigma", sf.min_sigma},
      {"fixture_violation", {{"ticks", sf.fixture_violation.count},
                             {"first_t_s", sf.fixture_violation.first_s},
                             {"peak_pos_mm", sf.peak_violation_pos_m * 1e3},
                             {"peak_ori_deg", RadToDeg(sf.peak_violation_ori_rad)},
                             {"bound_pos_mm", s.loop.bound_pos_m * 1e3},
                             {"bound_ori_deg", RadToDeg(s.loop.bound_ori_rad)}}},
      {"ringing", {{"rings", sf.ring.rings},
                   {"hf_rms_linear_mps", sf.ring.hf_rms_linear_mps},
                   {"hf_rms_angular_radps", sf.ring.hf_rms_angular_radps},
                   {"frequency_hz", sf.ring.frequency_hz},
                   {"windows", sf.ring.windows},
                   {"ringing_windows", sf.ring.ringing_windows},
                   {"chatter", {{"windows", sf.ring.chatter.windows},
                                {"worst_t_s", sf.ring.chatter.t_s},
                                {"worst_block", sf.ring.chatter.angular ? "angular" : "linear"},
                                {"worst_frequency_hz", sf.ring.chatter.frequency_hz},
                                {"worst_hf_rms", sf.ring.chatter.hf_rms},
                                {"worst_command_rms", sf.ring.chatter.command_rms},
                                {"share", s.loop.ring.chatter_share}}},
                   {"cutoff_hz", s.loop.ring.cutoff_hz},
                   {"limit_linear_mps", s.loop.ring.linear_mps},
                   {"limit_angular_radps", s.loop.ring.angular_radps},
                   {"window_s", s.loop.ring.window_s}}},
      {"target_jump_t_s", sf.target_jump_s},
      {"max_tcp_speed_mps", sf.max_tcp_speed_mps},
      {"max_tcp_angular_speed_radps", sf.max_tcp_angular_radps},
      // What the simulator measured against what the law said (the errors
      // above are the measured ones), and where the safety net stepped in.
      {"law_error", {{"reported_ticks", sf.law_error_reported_ticks},
                     {"mismatch_ticks", sf.law_error_mismatch.count},
                     {"first_mismatch_t_s", sf.law_error_mismatch.first_s},
                     {"max_gap_pos_mm", sf.max_law_error_gap_pos_m * 1e3},
                     {"max_gap_ori_deg", RadToDeg(sf.max_law_error_gap_ori_rad)},
                     {"tolerance_pos_mm", kLawErrorTolerance_m * 1e3},
                     {"tolerance_ori_deg", RadToDeg(kLawErrorTolerance_rad)}}},
      {"safety_net_limited", event(sf.net_limited.count, sf.net_limited.first_s)},
      {"boundaries", contacts}};
  if (result.hand_script_length_s >= 0)
    j["hand_script"] = {{"progress_s", result.hand_script_s},
                        {"length_s", result.hand_script_length_s},
                        {"finished", result.hand_script_finished()},
                        {"stalled", result.hand_script_stalled()},
                        {"duration_shorter_than_script", result.duration_shorter_than_script()}};
  if (std::string(result.hand_source) == "replay" || std::string(result.hand_source) == "input") {  // not the script: said, with its caps
    j["hand_input"] = {{"source", result.hand_source},
                       {"recorded_steps", s.loop.hand_replay ? static_cast<long>(s.loop.hand_replay->wrench_B.size()) : -1},
                       {"capped", {{"steps", sf.input_capped.count}, {"first_t_s", sf.input_capped.first_s}}},
                       {"max_force_N", s.loop.input_max_force_N},
                       {"max_torque_Nm", s.loop.input_max_torque_Nm}};
  }
  // D in the base frame at t = 0, the TCP on its start pose (the loader's).
  ordered_json rows = ordered_json::array();
  for (int r = 0; r < 6; ++r) {
    ordered_json row = ordered_json::array();
    for (const Vec6& c : s.fixture_D_start_B) row.push_back(c[r]);
    rows.push_back(row);
  }
  j["fixture"] = {{"D_base", rows}};
  const auto vec = [](const Vec6& v) { return std::vector<double>(v.data(), v.data() + 6); };
  // The paper's law reads the mode, k_d and k_V; another law (a plugin's, one
  // in Python) only what it chooses to, so the summary claims for it only the
  // scenario's admittance (which laws are given), and no mode: the one it ran
  // each tick is ticks.csv's `mode` column.
  const bool paper_law = s.law_name == "paper" && s.law_from.empty();
  j["gains"] = {{"c_U", vec(s.control.gains.c_U)}, {"c_V", vec(s.control.gains.c_V)}};
  if (paper_law) j["gains"]["k_d"] = s.control.k_d, j["gains"]["k_V"] = s.control.k_V_per_s;
  j["mode"] = paper_law ? ordered_json(ToString(s.control.mode)) : ordered_json(nullptr);
  j["law"] = s.law_name;
  if (!s.law_from.empty()) j["law_from"] = s.law_from;
  if (!s.plugin_path.empty())
    j["law_plugin"] = {{"path", s.plugin_path},
                       {"sha256", s.provenance.plugin_sha256},
                       {"built_for", s.provenance.plugin_built_for}};
  if (!s.law_from.empty())
    j["law_code_sha256"] = s.law_code_sha256.empty() ? ordered_json("unhashed") : ordered_json(s.law_code_sha256);
  if (const TargetMotion& tm = s.loop.target_motion; tm.moving()) {
    // Eq. (19) against where the target was, not where the navigation said.
    const double n = m.ticks ? static_cast<double>(m.ticks) : 1;
    j["tracking"] = {{"err_pos_mm", {{"mean", m.sum_true_pos_mm / n}, {"max", m.max_true_pos_mm}}},
                     {"err_ori_deg", {{"mean", m.sum_true_ori_deg / n}, {"max", m.max_true_ori_deg}}},
                     {"amplitude_mm", tm.amplitude_m.norm() * 1e3},
                     {"period_s", tm.period_s},
                     {"nav_rate_hz", tm.nav_rate_hz},
                     {"nav_latency_s", tm.nav_latency_s},
                     {"nav_noise_mm", tm.nav_noise_m * 1e3},
                     {"track_rows", tm.track.size()}};
  }
  return j.dump(2) + "\n";
}

void WriteSummary(const std::string& path, const Scenario& s, const RobotModel& robot,
                  const RunResult& result, const RunMetrics& metrics) {
  WriteTextFile(path, SummaryJson(s, robot, result, metrics));
}

const std::vector<RunFlag>& RunFlags() {
  static const std::vector<RunFlag> flags = {
      {"fixture_violation_ticks", "bound_exceeded", "fixture bound exceeded",
       [](const RunResult& r) { return r.safety.fixture_violation.count; }},
      {"law_error_mismatch_ticks", "mismatch", "law error mismatch",
       [](const RunResult& r) { return r.safety.law_error_mismatch.count; }},
      {"net_limited_ticks", "net_limited", "limited by the safety net",
       [](const RunResult& r) { return r.safety.net_limited.count; }},
      {"rings", "ringing", "ringing", [](const RunResult& r) { return r.safety.ring.rings ? 1L : 0L; }},
      {"chatter_windows", "chatter", "chatter", [](const RunResult& r) { return r.safety.ring.chatter.windows; }},
      {"hand_stalled", "stalled", "hand script stalled",
       [](const RunResult& r) {
         return r.status == RunStatus::kCompleted && r.hand_script_stalled() ? 1L : 0L;
       }},
  };
  return flags;
}

std::vector<long> FlagCounts(const RunResult& result) {
  std::vector<long> counts;
  for (const RunFlag& f : RunFlags()) counts.push_back(f.count(result));
  return counts;
}

std::string FlagWords(const std::vector<long>& counts) {
  std::string words;
  for (std::size_t i = 0; i < counts.size() && i < RunFlags().size(); ++i)
    if (counts[i] != 0) words += (words.empty() ? "" : ", ") + std::string(RunFlags()[i].words);
  return words;
}

long SummaryDigest::flag(const std::string& key) const {
  for (std::size_t i = 0; i < RunFlags().size(); ++i)
    if (key == RunFlags()[i].key) return flags.at(i);
  throw std::out_of_range("no run flag " + key);
}

SummaryDigest ParseSummary(const std::string& text, const std::string& name) {
  using nlohmann::ordered_json;
  SummaryDigest d;
  try {
    const ordered_json j = ordered_json::parse(text);
    const std::string status = j.at("status").get<std::string>();
    const std::optional<RunStatus> known = ValueIn(kRunStatusNames, status.c_str());
    if (!known) throw InputError(name + ": status \"" + status + "\" is not one vfsim writes");
    d.status = *known;
    if (j.contains("law_plugin")) d.code = "plugin sha256 " + j.at("law_plugin").at("sha256").get<std::string>();
    if (j.contains("law_code_sha256"))
      d.code = j.value("law_from", std::string("code")) + " " +
               (j.at("law_code_sha256") == "unhashed" ? "unhashed" : "sha256 " + j.at("law_code_sha256").get<std::string>());
    const ordered_json& flags = j.at("flags");
    for (std::size_t i = 0; i < RunFlags().size(); ++i) d.flags[i] = flags.at(RunFlags()[i].key).get<long>();
    const ordered_json& m = j.at("metrics");
    d.mean_pos_mm = m.at("err_pos_mm").at("mean").get<double>();
    d.max_pos_mm = m.at("err_pos_mm").at("max").get<double>();
    d.mean_ori_deg = m.at("err_ori_deg").at("mean").get<double>();
    d.max_ori_deg = m.at("err_ori_deg").at("max").get<double>();
    d.t_half_pos_s = m.at("t_half_pos_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name + ": not a summary.json vfsim wrote (" + e.what() + ")");
  }
  return d;
}

SummaryDigest ReadSummary(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(path + ": cannot read");
  return ParseSummary(text.str(), path);
}

}  // namespace vfsim
