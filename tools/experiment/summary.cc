// summary.json, written and read back in one place.
#include "tools/experiment/summary.h"

#include "controller/units.h"

#include <cmath>
#include <limits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <nlohmann/json.hpp>
#include <nlohmann/json.hpp>

#include "tools/scenario/build_info.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/schema.h"
#include "tools/scenario/text_file.h"

namespace vfsim {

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
                        {"contact_ticks", c.contact.count},
                        {"first_contact_t_s", c.contact.first_s},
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
      {"boundaries", contacts},
      {"tissue", {{"contact_ticks", sf.tissue_contact.count},
                  {"first_contact_t_s", sf.tissue_contact.first_s},
                  {"max_force_N", sf.max_tissue_force_N},
                  {"max_depth_mm", sf.max_tissue_depth_m * 1e3},
                  {"law_sees", ToString(s.loop.tissue_seen)}}}};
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

namespace {

constexpr double kAnyNumber = std::numeric_limits<double>::infinity();
constexpr long kMaxCount = 1L << 53;

// summary.json's fields, declared once: ParseSummary reads through them (the
// digest's own fields checked and kept, every other one known by name, any
// key the declaration lacks refused with file:line) and `vfsim schema --kind
// summary` documents them. SummaryJson writes them; a test walks what it
// writes against this declaration. A leaf the digest does not keep is
// documented with its type and unit and read as present (its value is the
// writer's: null where a number is not finite).
struct Summary {
  Archive* a;
  SummaryDigest* d;

  // A leaf the digest does not keep, of the type `declare` declares it as
  // (documenting); reading, known by name. `always`: written by every run.
  template <typename T, typename Declare>
  void Leaf(const char* key, const char* doc, bool always, Declare declare) const {
    if (a->reading()) return a->External(key, doc, "");
    T v{};
    declare(&v);
    if (always) a->Required(key, "");
  }
  void Num(const char* key, const char* unit, const char* doc, bool always = true) const {
    Leaf<double>(key, doc, always, [&](double* v) { a->Number(key, v, -kAnyNumber, kAnyNumber, unit, doc); });
  }
  void Count(const char* key, const char* doc) const {
    Leaf<long>(key, doc, true, [&](long* v) { a->Integer(key, v, -1, kMaxCount, "", doc); });
  }
  void Flag(const char* key, const char* doc) const {
    Leaf<bool>(key, doc, true, [&](bool* v) { a->Bool(key, v, doc); });
  }
  void Str(const char* key, const char* doc) const {
    Leaf<std::string>(key, doc, true, [&](std::string* v) { a->Text(key, v, doc); });
  }
  // A value that may be null, or is a list: documented by its JSON shape.
  void Shape(const char* key, const char* doc, const char* shape) const { a->External(key, doc, shape); }
  template <typename Body>
  void Map(const char* key, const char* doc, Body body) const {
    a->Child(key, doc, [&](Archive* c) { body(Summary{c, d}); });
  }
  template <typename Body>
  void Optional(const char* key, const char* doc, const char* when, Body body) const {
    a->OptionalChild(key, doc, when, [&](Archive* c) { body(Summary{c, d}); });
  }
  void Event(const char* key, const char* doc) const {
    Map(key, doc, [](const Summary& e) {
      e.Count("ticks", "how many ticks");
      e.Num("first_t_s", "s", "the first, run time (-1: never)");
    });
  }
  // Mean and max of an error, kept in the digest when `mean`/`max` are given.
  void Error(const char* key, const char* unit, const char* doc, double* mean, double* max) const {
    Map(key, doc, [&](const Summary& e) {
      if (mean) {
        RequiredNumber(e.a, "mean", mean, -kAnyNumber, kAnyNumber, unit, "over the run's ticks, Eq. (19)");
        RequiredNumber(e.a, "max", max, -kAnyNumber, kAnyNumber, unit, "the largest at a tick");
      } else {
        e.Num("mean", unit, "over the run's ticks, Eq. (19)");
        e.Num("max", unit, "the largest at a tick");
      }
    });
  }
};

void DeclareSummary(const Summary& s) {
  Archive* a = s.a;
  SummaryDigest* d = s.d;
  s.Str("vfsim_version", "the vfsim that wrote it");
  s.Map("provenance", "the code and the files that made the run", [](const Summary& p) {
    p.a->Text("git_commit", &p.d->git_commit, "the commit vfsim was built from (-dirty: with changes)");
    p.a->Required("git_commit", "");
    p.Str("scenario_sha256", "the scenario file's SHA-256");
    p.Shape("model", "the model file's name (null: none)", R"({"type": ["string", "null"]})");
    p.Str("model_sha256", "its SHA-256");
    p.Shape("tool", "the tool file's name (null: none)", R"({"type": ["string", "null"]})");
    p.Shape("tool_sha256", "its SHA-256 (null: none)", R"({"type": ["string", "null"]})");
  });
  s.Str("scenario", "the scenario's name");
  s.Count("seed", "the run's seed");
  std::string status = ToString(d->status);
  std::vector<std::string> statuses;
  for (const EnumName<RunStatus>& e : kRunStatusNames) statuses.push_back(e.name);
  a->Choice("status", &status, statuses, "how the run ended");
  a->Required("status", "completed, fault or interrupted");
  if (a->reading()) d->status = *ValueIn(kRunStatusNames, status.c_str());
  a->Child("flags", "what keeps a completed run from being clean, each a count (details under `safety`)", [&](Archive* f) {
    for (std::size_t i = 0; i < RunFlags().size(); ++i) {
      f->Integer(RunFlags()[i].key, &d->flags[i], 0, kMaxCount, "", RunFlags()[i].words);
      f->Required(RunFlags()[i].key, "a whole number");
    }
  });
  s.Shape("fault", "null, or what stopped the run: {kind, detail, t_s, stop: {hold_s, max_joint_speed_radps, "
                   "final_joint_speed_radps}}",
          R"({"type": ["object", "null"]})");
  s.Flag("interrupted", "Ctrl-C or SIGTERM ended it");
  s.Num("duration_s", "s", "the scenario's duration");
  s.Count("command_delay_steps", "physics steps between a command and the servo");
  s.Num("sim_time_s", "s", "the run time simulated");
  s.Count("ticks", "controller ticks");
  s.Count("steps", "physics steps of the run proper");
  s.Map("metrics", "Eq. (19) over the run, as in Tables I-II", [&](const Summary& m) {
    m.Error("err_pos_mm", "mm", "|e_Vp|", &d->mean_pos_mm, &d->max_pos_mm);
    m.Error("err_ori_deg", "deg", "|e_Vr|", &d->mean_ori_deg, &d->max_ori_deg);
    m.Num("err_pos_first_mm", "mm", "|e_Vp| at the first tick");
    m.Num("err_pos_last_mm", "mm", "at the last");
    RequiredNumber(m.a, "t_half_pos_s", &d->t_half_pos_s, -kAnyNumber, kAnyNumber, "s",
                   "when |e_Vp| first fell to half the first (-1: never)");
    m.Num("hand_force_max_N", "N", "the largest force the hand put on the handle");
    m.Num("hand_torque_max_Nm", "N m", "the largest torque");
    m.Num("tcp_travel_max_mm", "mm", "the farthest the TCP got from its first tick");
    m.Num("hand_script_s", "s", "how far the hand's script's clock got (-1: no hand)");
    m.Num("hand_script_length_s", "s", "the script's length (-1: no hand)");
  });
  s.Map("safety", "what held the arm back; none of it stopped the run", [](const Summary& f) {
    f.Event("twist_limited", "the controller's twist limits scaled the command");
    f.Event("joint_speed_limited", "a joint's speed limit scaled it");
    f.Count("limited_ticks", "either of the two");
    f.Event("joint_limit", "a joint approaching a position limit scaled it");
    f.Shape("joint_limit_first_joint", "which joint, the first time (null: none)", R"({"type": ["string", "null"]})");
    f.Event("near_singular", "the Jacobian's sigma_min below the DLS threshold");
    f.Num("min_jacobian_sigma", "", "the smallest sigma_min seen");
    f.Map("fixture_violation", "|e_Vp| or |e_Vr| beyond the fixture's bound", [](const Summary& v) {
      v.Count("ticks", "how many ticks");
      v.Num("first_t_s", "s", "the first (-1: never)");
      v.Num("peak_pos_mm", "mm", "the largest |e_Vp| while beyond it");
      v.Num("peak_ori_deg", "deg", "the largest |e_Vr| while beyond it");
      v.Num("bound_pos_mm", "mm", "the bound (fixture.bound)");
      v.Num("bound_ori_deg", "deg", "the bound");
    });
    f.Map("ringing", "the commanded twist above the hand's band (loop.ring)", [](const Summary& r) {
      r.Flag("rings", "the loop rang");
      r.Num("hf_rms_linear_mps", "m/s", "the high-passed linear command's rms, worst window");
      r.Num("hf_rms_angular_radps", "rad/s", "the angular one's");
      r.Num("frequency_hz", "Hz", "where it rang");
      r.Count("windows", "windows measured");
      r.Count("ringing_windows", "windows above the limits");
      r.Map("chatter", "the command reversing tick by tick", [](const Summary& c) {
        c.Count("windows", "windows that chattered");
        c.Num("worst_t_s", "s", "the worst's run time");
        c.Str("worst_block", "linear or angular");
        c.Num("worst_frequency_hz", "Hz", "its frequency");
        c.Num("worst_hf_rms", "m/s or rad/s", "its high-passed rms");
        c.Num("worst_command_rms", "m/s or rad/s", "the command's rms there");
        c.Num("share", "", "the share of the command above which a window chatters");
      });
      r.Num("cutoff_hz", "Hz", "the high-pass");
      r.Num("limit_linear_mps", "m/s", "the linear limit");
      r.Num("limit_angular_radps", "rad/s", "the angular limit");
      r.Num("window_s", "s", "the window");
    });
    f.Num("target_jump_t_s", "s", "an injected target jump (-1: none)");
    f.Num("max_tcp_speed_mps", "m/s", "the largest measured TCP speed");
    f.Num("max_tcp_angular_speed_radps", "rad/s", "the largest angular one");
    f.Map("law_error", "the law's own error against the simulator's measurement", [](const Summary& l) {
      l.Count("reported_ticks", "ticks the law reported one");
      l.Count("mismatch_ticks", "ticks beyond the tolerance");
      l.Num("first_mismatch_t_s", "s", "the first (-1: never)");
      l.Num("max_gap_pos_mm", "mm", "the largest gap");
      l.Num("max_gap_ori_deg", "deg", "the largest angular gap");
      l.Num("tolerance_pos_mm", "mm", "the tolerance");
      l.Num("tolerance_ori_deg", "deg", "the tolerance");
    });
    f.Event("safety_net_limited", "the safety net limited the law's twist");
    f.a->List("boundaries", "per boundary of the fixture, in order", [&](Archive* e, int) {
      const Summary b{e, f.d};
      b.Str("shape", "half_space, sphere, cylinder or mesh");
      b.Str("side", "keep_out or keep_in");
      b.Count("contact_ticks", "ticks at or past it");
      b.Num("first_contact_t_s", "s", "the first (-1: never)");
      b.Num("deepest_mm", "mm", "the deepest it was passed");
      b.Shape("closest_mm", "the closest the tool (its clearance ball about the TCP, and along its shaft when one is held) came, "
              "negative past it (null: never near)",
              R"({"type": ["number", "null"]})");
    });
    f.a->Child("tissue", "the tool on the scene's tissue geoms (none: all zero)", [&](Archive* e) {
      const Summary t{e, f.d};
      t.Count("contact_ticks", "ticks in contact");
      t.Num("first_contact_t_s", "s", "the first (-1: never)");
      t.Num("max_force_N", "N", "the largest contact force on the tool");
      t.Num("max_depth_mm", "mm", "the deepest the tool went into it");
      t.Str("law_sees", "what the law was given: sum (the sensor's reading) or hand_only (the contact taken out)");
    });
  });
  s.Optional("hand_script", "the scripted hand's clock", "absent without a hand", [](const Summary& h) {
    h.Num("progress_s", "s", "how far its clock got");
    h.Num("length_s", "s", "the script's length");
    h.Flag("finished", "the script ran to its end");
    h.Flag("stalled", "its clock waited more than 0.1 s in all (the fixture holding the tool)");
    h.Flag("duration_shorter_than_script", "the run was shorter than the script");
  });
  s.Optional("hand_input", "an input from outside the loop, and its caps", "absent for the scripted hand",
             [](const Summary& h) {
               h.Str("source", "replay (a recording) or input (a live device)");
               h.Count("recorded_steps", "the recording's steps (-1: live)");
               h.Map("capped", "steps whose wrench was cut to the effort caps", [](const Summary& c) {
                 c.Count("steps", "how many");
                 c.Num("first_t_s", "s", "the first (-1: never)");
               });
               h.Num("max_force_N", "N", "the force cap");
               h.Num("max_torque_Nm", "N m", "the torque cap");
             });
  s.Map("fixture", "", [](const Summary& f) {
    f.Shape("D_base", "D (Eq. 2) in the base frame at t = 0, the TCP on its start pose: 6 rows",
            R"({"type": "array", "items": {"type": "array", "items": {"type": "number"}}})");
  });
  s.Map("gains", "the scenario's admittance, and the paper's law's compensation gains", [](const Summary& g) {
    g.Shape("c_U", "Eq. 6-7's c_U, 6 values (linear first)", R"({"type": "array", "items": {"type": "number"}})");
    g.Shape("c_V", "c_V, 6 values", R"({"type": "array", "items": {"type": "number"}})");
    g.Num("k_d", "", "Eq. 15's k_d (the paper's law only; absent for another)", /*always=*/false);
    g.Num("k_V", "1/s", "Eq. 18's k_V (the paper's law only; absent for another)", /*always=*/false);
  });
  s.Shape("mode", "the paper's law's mode (null: another law; its mode per tick is ticks.csv's)",
          R"({"type": ["string", "null"]})");
  s.Str("law", "control.law");
  std::string law_from;
  a->Text("law_from", &law_from, "where a law given in code came from (python)", "absent for a scenario's law");
  std::string plugin_sha;
  a->OptionalChild("law_plugin", "the plugin the law came from", "absent without one", [&](Archive* p) {
    const Summary q{p, d};
    q.Str("path", "its path");
    p->Text("sha256", &plugin_sha, "its SHA-256", "(required)");
    p->Required("sha256", "text");
    q.Str("built_for", "the vfsim version it was built for");
  });
  std::string code_sha;
  a->Text("law_code_sha256", &code_sha, "the law's code's SHA-256, or unhashed (a law given in code)",
          "absent for a scenario's law");
  if (a->reading()) {
    if (!plugin_sha.empty()) d->code = "plugin sha256 " + plugin_sha;
    if (a->Has("law_code_sha256"))
      d->code = (law_from.empty() ? std::string("code") : law_from) + " " +
                (code_sha == "unhashed" ? std::string("unhashed") : "sha256 " + code_sha);
  }
  s.Optional("tracking", "Eq. (19) against where a moving target was, not where the navigation said",
             "absent for a target at rest", [](const Summary& k) {
               k.Error("err_pos_mm", "mm", "|e_Vp| against the true target", nullptr, nullptr);
               k.Error("err_ori_deg", "deg", "|e_Vr| against it", nullptr, nullptr);
               k.Num("amplitude_mm", "mm", "the motion's amplitude");
               k.Num("period_s", "s", "its period");
               k.Num("nav_rate_hz", "Hz", "the navigation's rate (0: the true pose every tick)");
               k.Num("nav_latency_s", "s", "its latency");
               k.Num("nav_noise_mm", "mm", "its noise per axis");
               k.Count("track_rows", "a recorded track's rows (0: none)");
             });
}

}  // namespace

SummaryDigest ParseSummary(const std::string& text, const std::string& name) {
  SummaryDigest d;
  const Layer layer{LoadYaml(text, name, /*with_lines=*/true), name};  // JSON is YAML: lines for the messages
  if (!layer.node.IsMap()) throw InputError(name + ": not a summary.json vfsim wrote (allowed: a JSON object)");
  ReadArchive a(ScenarioReader({layer}, "", YAML::Node(YAML::NodeType::Map)));
  DeclareSummary(Summary{&a, &d});
  a.Finish();
  return d;
}

FieldDoc SummarySchema() {
  return DocumentOf<SummaryDigest>([](Archive* a, SummaryDigest* d) { DeclareSummary(Summary{a, d}); });
}

SummaryDigest ReadSummary(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(path + ": cannot read");
  return ParseSummary(text.str(), path);
}

}  // namespace vfsim
