// Loading a scenario: the layers (--set, the fit, the variant, the base),
// the fields through the schema, then what needs the model.
#include "tools/scenario/scenario.h"

#include "tools/scenario/build_info.h"
#include "tools/scenario/input_csv.h"

#include "tools/scenario/file_kind.h"
#include "tools/scenario/fit_file.h"
#include "tools/scenario/law_plugins.h"
#include "tools/scenario/sha256.h"

#include <algorithm>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "controller/parameter_check.h"
#include "controller/path.h"
#include "sim/kinematics.h"
#include "sim/mesh_region.h"
#include "tools/scenario/scenario_schema.h"

namespace vfsim {

namespace fs = std::filesystem;

std::string ModelsDir() {
  if (const char* env = std::getenv("VFSIM_MODELS")) return env;
  std::error_code ec;
  if (fs::is_directory(SourceDir() + "/models", ec)) return SourceDir() + "/models";
  return VFSIM_INSTALLED_MODELS;  // an installed library, its source tree gone
}

Mat3 RpyToMatrix(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Vec3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Vec3::UnitX()))
      .toRotationMatrix();
}

namespace {

YAML::Node ParseFile(const std::string& file, std::string* sha256 = nullptr) {
  return ReadYamlFile(file, "scenario file", sha256);
}

Transform ToTransform(const PoseFields& p) { return Transform{RpyToMatrix(p.rpy_rad), p.p_m}; }

// `robot.tool`: none, a name in models/tools/, or a path to an .xml file.
std::string ResolveTool(const std::string& tool, const ScenarioReader& r) {
  if (tool == "none") return "";
  const fs::path given = tool.size() > 4 && tool.substr(tool.size() - 4) == ".xml"
                             ? fs::path(tool)
                             : fs::path("tools") / (tool + ".xml");
  const fs::path path = ResolvedPath(given.string(), ModelsDir());
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    std::string names = "none";
    for (const auto& e : fs::directory_iterator(fs::path(ModelsDir()) / "tools", ec))
      if (e.path().extension() == ".xml") names += ", " + e.path().stem().string();
    r.Fail("robot.tool", "no tool file " + path.string(), names + ", or a path to an .xml file");
  }
  return path.string();
}

// A CSV a scenario key names, read a line at a time (a trailing \r
// dropped): unreadable, it is refused at the key; what is wrong in it is
// refused with the CSV's own file:line and where the scenario named it.
class KeyedCsv {
 public:
  KeyedCsv(const std::string& path, const std::string& key, const std::string& allowed, const ScenarioReader& r)
      : path_(path), in_(path), named_at_(" [read for " + key + " at " + r.WhereIs(key) + "]") {
    std::error_code ec;
    if (!in_ || fs::is_directory(path, ec)) r.Fail(key, "cannot read " + path, allowed);
  }
  bool Next(std::string* line) {
    if (!std::getline(in_, *line)) return false;
    ++number_;
    if (!line->empty() && line->back() == '\r') line->pop_back();
    return true;
  }
  // "file:N: " of the line last read.
  std::string Where() const { return path_ + ":" + std::to_string(number_) + ": "; }
  [[noreturn]] void Refuse(const std::string& message) const { throw InputError(message + named_at_); }

 private:
  std::string path_;
  std::ifstream in_;
  std::string named_at_;
  long number_ = 0;
};

// The next comma-separated cell of a row as a finite number; false if there
// is none or it is not one (*cell holds what was there).
bool NumberCell(std::stringstream* row, std::string* cell, double* v) {
  char* end = nullptr;
  return std::getline(*row, *cell, ',') && (*v = std::strtod(cell->c_str(), &end), end != cell->c_str()) && !*end &&
         std::isfinite(*v);
}

// target.motion.track_csv: "t_s,x_mm,y_mm,z_mm", strictly increasing times,
// offsets within 500 mm.
std::vector<std::pair<double, Vec3>> ReadTrack(const std::string& path, const ScenarioReader& r) {
  KeyedCsv csv(path, "target.motion.track_csv", "a CSV file, relative to the scenario file", r);
  const char* kHeader = "t_s,x_mm,y_mm,z_mm";
  std::string line;
  csv.Next(&line);
  if (line != kHeader) csv.Refuse(path + ":1: the header is '" + line + "' (allowed: " + kHeader + ")");
  std::vector<std::pair<double, Vec3>> track;
  while (csv.Next(&line)) {
    if (line.empty()) continue;
    const std::string where = csv.Where();
    if (track.size() >= 1000000) csv.Refuse(where + "more than 1000000 rows (allowed: at most 1000000)");
    double v[4];
    std::stringstream ss(line);
    std::string cell;
    for (int i = 0; i < 4; ++i) {
      const char* column[] = {"t_s", "x_mm", "y_mm", "z_mm"};
      if (!NumberCell(&ss, &cell, &v[i]))
        csv.Refuse(where + column[i] + ": '" + cell + "' is not a number (allowed: 4 numbers a row, " + kHeader + ")");
      if (i > 0 && std::abs(v[i]) > 500)
        csv.Refuse(where + column[i] + ": " + cell + " is out of range (allowed: -500 .. 500 mm)");
    }
    if (std::getline(ss, cell, ',')) csv.Refuse(where + "more than 4 columns (allowed: " + std::string(kHeader) + ")");
    if (!track.empty() && !(v[0] > track.back().first))
      csv.Refuse(where + "t_s: " + ShortestDecimal(v[0]) + " is not after the row before (allowed: increasing times)");
    track.emplace_back(v[0], Vec3(v[1], v[2], v[3]) / 1000);
  }
  if (track.size() < 2) csv.Refuse(path + ": " + std::to_string(track.size()) + " rows (allowed: at least 2)");
  return track;
}

// hand.replay.file: an input.csv (tools/scenario/input_csv.h) of the model's
// physics rate within the scenario's effort caps.
std::shared_ptr<const RecordedInput> ReadInputCsv(const std::string& path, double dt, const HandEffort& caps,
                                                  const ScenarioReader& r) {
  KeyedCsv csv(path, "hand.replay.file", "an input.csv, relative to the scenario file", r);
  std::string line;
  csv.Next(&line);
  if (line.rfind("# vfsim input.csv v", 0) != 0)
    csv.Refuse(path + ":1: not a vfsim input.csv (allowed: its first line '" + kInputCsvVersionLine + "')");
  if (line != kInputCsvVersionLine)
    csv.Refuse(path + ":1: '" + line + "' is another version of input.csv (allowed: v1, '" + kInputCsvVersionLine + "')");
  csv.Next(&line);
  if (line != kInputCsvHeader) csv.Refuse(path + ":2: the header is '" + line + "' (allowed: " + kInputCsvHeader + ")");
  auto recorded = std::make_shared<RecordedInput>();
  std::vector<Vec6>* rows = &recorded->wrench_B;
  const char* column[] = {"step", "t_s", "fx_N", "fy_N", "fz_N", "tx_Nm", "ty_Nm", "tz_Nm"};
  std::string modes;
  for (const auto& m : kCompensationModeNames) modes += (modes.empty() ? "" : ", ") + std::string(m.name);
  while (csv.Next(&line)) {
    if (line.empty()) continue;
    const std::string where = csv.Where();
    if (static_cast<long>(rows->size()) >= kInputCsvMaxRows)
      csv.Refuse(where + "more than " + std::to_string(kInputCsvMaxRows) + " rows (allowed: at most 10 minutes at 1538 Hz)");
    double v[8];
    std::stringstream ss(line);
    std::string cell;
    for (int i = 0; i < 8; ++i)
      if (!NumberCell(&ss, &cell, &v[i]))
        csv.Refuse(where + column[i] + ": '" + cell + "' is not a number (allowed: 8 numbers and a mode a row, " +
                   kInputCsvHeader + ")");
    if (!std::getline(ss, cell, ',')) csv.Refuse(where + "mode: missing (allowed: " + modes + ")");
    bool known = false;
    for (const auto& m : kCompensationModeNames)
      if (cell == m.name) recorded->mode.push_back(m.value), known = true;
    if (!known) csv.Refuse(where + "mode: '" + cell + "' is not one of the modes (allowed: " + modes + ")");
    if (std::getline(ss, cell, ',')) csv.Refuse(where + "more than 9 columns (allowed: " + std::string(kInputCsvHeader) + ")");
    const long step = static_cast<long>(rows->size());
    if (v[0] != static_cast<double>(step))
      csv.Refuse(where + "step: " + ShortestDecimal(v[0]) + " (allowed: " + std::to_string(step) + ", one row per step from 0)");
    if (std::abs(v[1] - step * dt) > 1e-6)
      csv.Refuse(where + "t_s: " + ShortestDecimal(v[1]) + " is not step x the model's time step (allowed: " +
                 ShortestDecimal(step * dt) + " s, recorded at the model's physics rate)");
    const Vec6 w = (Vec6() << v[2], v[3], v[4], v[5], v[6], v[7]).finished();
    if (w.head<3>().norm() > caps.max_force_N * (1 + 1e-12))
      csv.Refuse(where + "a force of " + ShortestDecimal(w.head<3>().norm()) +
                 " N (allowed: at most hand.effort.max_force_N, " + ShortestDecimal(caps.max_force_N) + " N)");
    if (w.tail<3>().norm() > caps.max_torque_Nm * (1 + 1e-12))
      csv.Refuse(where + "a torque of " + ShortestDecimal(w.tail<3>().norm()) +
                 " N m (allowed: at most hand.effort.max_torque_Nm, " + ShortestDecimal(caps.max_torque_Nm) + " N m)");
    rows->push_back(w);
  }
  if (rows->empty()) csv.Refuse(path + ": no rows (allowed: at least one step)");
  return recorded;
}

// A library's refusal, at the file and line of the key it names.
[[noreturn]] void Refuse(const ScenarioReader& r, const ParameterError& e) {
  r.Fail(e.key(), e.problem(), e.allowed());
}

// The fixture library's field (controller/: a unit's "units[1].direction", a
// PathSpec's "waypoints" or "waypoints[2]") as the scenario's key; a
// boundary's key is the one the loader handed it.
[[noreturn]] void RefuseFixture(const ScenarioReader& r, const ParameterError& e) {
  const std::string& f = e.key();
  std::string key = f;
  if (f.rfind("waypoints", 0) == 0) key = "fixture.path." + f + (f.find('[') != std::string::npos ? ".p_mm" : "");
  else if (f.rfind("units[", 0) == 0) key = "fixture." + f;
  r.Fail(key, e.problem(), e.allowed());
}

// The region of mesh geom `geom` (a boundary's or a surface's, at `key`): its
// mesh as the model places it, in the base frame, or (frame target) in the
// target's frame where the target starts, so it moves with the target from
// there.
std::shared_ptr<const RegionDistance> MeshRegionOf(const std::string& geom, UnitFrame frame, const RobotModel& robot,
                                                   const Transform& target, const ScenarioReader& r,
                                                   const std::string& key) {
  if (geom.empty()) r.Fail(key + ".geom", "not given", "the name of a mesh geom of the model (shape: mesh)");
  try {
    return MeshRegion::FromGeom(robot.m(), geom, frame == UnitFrame::kTarget ? target.Inverse() : Transform{});
  } catch (const ModelError& e) {
    r.Fail(key + ".geom", e.what(), "a closed mesh geom fixed in the world of " + robot.path());
  }
}

// "a non-zero 3-vector" for a key that holds one.
void RequireNonZero(const ScenarioReader& r, const std::string& key, const Vec3& v, const char* what) {
  if (!(v.norm() > 1e-9)) r.Fail(key, "zero length", std::string("a non-zero 3-vector") + what);
}

// What the schema cannot say field by field, judged once, here: values
// against each other and against the model, in the file's keys and units.
// (Each field's own bounds are the schema's; the libraries only demand what
// their arithmetic needs, which these and the schema's bounds imply.)
void CheckAcrossFields(const ScenarioFields& f, const mjModel* m, const ScenarioReader& r) {
  const double physics_hz = 1.0 / m->opt.timestep;
  const long physics = std::lround(physics_hz);
  if (std::abs(physics_hz - physics) > 1e-6 * physics_hz)
    r.Fail("robot.model", "a physics rate of " + ShortestDecimal(physics_hz) + " Hz",
           "an MJCF whose timestep is 1 / a whole number of Hz (models/README.md)");
  const double rate = f.loop.control_rate_hz;
  if (std::abs(rate - std::lround(rate)) > 1e-6 * rate || std::lround(rate) > physics)
    r.Fail("loop.control_rate_hz", ShortestDecimal(rate) + " Hz",
           "a whole number of Hz up to the physics rate, " + std::to_string(physics) + " Hz");
  if (f.loop.command_delay_steps > physics)
    r.Fail("loop.command_delay_steps", std::to_string(f.loop.command_delay_steps) + " steps",
           "0 .. one second of physics steps, " + std::to_string(physics));
  if (!(f.loop.ring.cutoff_hz < rate / 2))
    r.Fail("loop.ring.cutoff_hz", ShortestDecimal(f.loop.ring.cutoff_hz) + " Hz is not below half the control rate",
           "below " + ShortestDecimal(rate / 2) + " Hz");
  const SupervisorThresholds& t = f.control.thresholds;
  if (!(t.pos_autonomous_m < t.pos_manual_m))
    r.Fail("control.thresholds.pos_autonomous_mm", "not below pos_manual_mm",
           "finite, 0 <= pos_autonomous_mm < pos_manual_mm");
  if (!(t.ori_autonomous_rad < t.ori_manual_rad))
    r.Fail("control.thresholds.ori_autonomous_deg", "not below ori_manual_deg",
           "finite, 0 <= ori_autonomous_deg < ori_manual_deg");
  // Whether or not the hand holds on: a disabled hand may carry a fit's values.
  for (std::size_t i = 0; i < f.hand.script.size(); ++i) {
    const HandSegment& g = f.hand.script[i];
    const std::string key = "hand.script[" + std::to_string(i) + "]." + ToString(g.motion) + ".";
    if (g.motion == HandMotion::kStroke) RequireNonZero(r, key + "direction", g.direction_B, " in the base frame");
    if (g.motion == HandMotion::kRotate) RequireNonZero(r, key + "axis", g.axis_B, " in the base frame");
  }
  RequireNonZero(r, "hand.effort.bias_direction", f.hand.effort.bias_direction_B, " in the base frame");
}

// The start: joint angles as given, or the TCP pose (the target unless
// stated) solved by IK. Returns the start TCP.
Transform ResolveStart(const ScenarioFields& f, const RobotModel& robot, const ScenarioReader& r, Scenario* s) {
  DataPtr scratch = robot.MakeData();
  const int n = robot.joints();
  if (f.joints_rad) {
    s->q0 = *f.joints_rad;  // robot.names.joints's count, which the model has (checked at its load)
    for (int j = 0; j < n; ++j)
      if (s->q0[j] < robot.q_min()[j] || s->q0[j] > robot.q_max()[j])
        r.Fail("start.joints_deg", "joint " + robot.names().joints[j] + " outside its range",
               "within the model's joint limits");
    return ForwardKinematics(robot, s->q0, scratch.get());
  }
  const Transform start_tcp = f.start_tcp ? ToTransform(*f.start_tcp) : s->target;
  if (f.ik_seed_rad.size() != n)  // the PA10's default, for an arm of another count
    r.Fail("start.ik_seed_deg", "missing: the default is the PA10's six angles and this arm has " + std::to_string(n) +
           " joints", std::to_string(n) + " numbers, deg, a pose on the branch the arm should take");
  const IkResult ik = SolveIk(robot, start_tcp, f.ik_seed_rad, scratch.get());
  if (!ik.converged && !f.start_tcp)  // the start is the target
    r.Fail("target", "the target pose is out of reach (the start defaults to it) from start.ik_seed_deg",
           "a TCP pose the arm reaches within its joint limits");
  if (!ik.converged)
    r.Fail("start.tcp", "the start pose is out of reach from start.ik_seed_deg",
           "a TCP pose the arm reaches within its joint limits");
  s->q0 = ik.q;
  // The target must be reachable too: the fixture is centred on it.
  if (!SolveIk(robot, s->target, s->q0, scratch.get()).converged)
    r.Fail("target", "the target pose is out of reach", "a TCP pose the arm reaches within its joint limits");
  return start_tcp;
}

// `calibration: {file, experiment}` in the scenario's own file (or a --set of
// it: another fit of the same scenarios, such as a reading's): the fitted
// values (tools/experiment/calibration.h) become two layers, the experiment's over the
// shared ones, below --set and above the file. A key the calibration sets may
// not be set in the file as well: one source for each value.
std::vector<Layer> CalibrationLayers(const std::string& file, const std::vector<Layer>& set_layers,
                                     const std::vector<Layer>& file_layers) {
  YAML::Node scratch(YAML::NodeType::Map);
  std::vector<Layer> with_sets(set_layers.begin(), set_layers.end());
  with_sets.insert(with_sets.end(), file_layers.begin(), file_layers.end());
  ScenarioReader top(with_sets, "", scratch);
  if (!top.Has("calibration")) return {};
  ScenarioReader c = top.Child("calibration");
  const std::string given = c.Text("file", "");
  const std::string experiment = c.Text("experiment", "");
  if (given.empty()) c.Fail("file", "missing", "a fit written by vfsim calibrate, relative to the scenario file");
  if (experiment.empty()) c.Fail("experiment", "missing", "an experiment named in the fit's `experiments`");
  c.Finish();
  const std::string path = PathBeside(file, given);
  const FitFile fit = ReadFit(path);
  std::string names;
  for (auto it = fit.experiments.begin(); it != fit.experiments.end(); ++it)
    names += (names.empty() ? "" : ", ") + it->first.as<std::string>();
  if (!fit.experiments[experiment])
    c.Fail("experiment", "'" + experiment + "' is not in " + path, names.empty() ? "none" : names);
  std::vector<Layer> layers{Layer{fit.experiments[experiment], path}, Layer{fit.shared, path}};
  for (const Layer& l : layers) {
    for (const auto& [key, node] : LeafNodes(l.node))
      for (const Layer& f : file_layers)
        if (const YAML::Node mine = NodeAt(f.node, key); mine.IsDefined())
        {
          std::string there = Where(l, node);
          there.resize(there.size() - 2);  // "file:line: " without its ": "
          throw InputError(Where(f, mine) + key + ": also set by the calibration at " + there +
                           " (allowed: one source for each value: remove it here)");
        }
  }
  return layers;
}

// Reads every field (the schema: tools/scenario/scenario_schema.cc), then checks
// and resolves what needs the model.
Scenario Resolve(const std::string& file, const std::vector<Layer>& layers, const std::string& default_name) {
  Scenario s;
  s.file = file;
  s.resolved = YAML::Node(YAML::NodeType::Map);
  ScenarioFields f;
  f.name = default_name;
  ReadArchive top(ScenarioReader(layers, "", s.resolved));
  Serialize(&top, &f);
  top.Finish();
  const ScenarioReader& r = top.reader();

  s.name = f.name;
  s.duration_s = f.duration_s;
  s.seed = static_cast<std::uint64_t>(f.seed);
  s.model_path = ResolvedPath(f.model, ModelsDir());
  s.tool_path = ResolveTool(f.tool, r);
  s.robot_names = f.robot_names;
  s.tissue = f.tissue;
  if (f.ee_tcp) s.ee_tcp = ToTransform(*f.ee_tcp);
  std::shared_ptr<const RobotModel> robot;
  try {
    robot = LoadRobot(s);
  } catch (const TissueError& e) {
    r.Fail("tissue.geoms[" + std::to_string(e.index) + "].geom", e.what(),
           "a geom of the model that touches the tool (contype/conaffinity), not the tool's own");
  } catch (const ModelError& e) {
    r.Fail("robot.model", e.what(), "an MJCF arm with the elements robot.names names; see models/README.md");
  }
  s.target = ToTransform(f.target);
  CheckAcrossFields(f, robot->m(), r);
  const Transform start_tcp = ResolveStart(f, *robot, r, &s);
  s.control = f.control;
  s.loop = f.loop;
  s.loop.twist_limits = s.control.limits;  // the safety net holds every law to the scenario's limits
  s.loop.boundary_pullback_per_s = s.control.k_V_per_s;  // and to its boundaries
  if (!f.track_csv.empty()) {
    const fs::path path = PathBeside(file, f.track_csv);
    s.loop.target_motion.track = ReadTrack(path.string(), r);
    // The resolved scenario names it absolutely: it is written elsewhere.
    s.resolved["target"]["motion"]["track_csv"] = fs::absolute(path).lexically_normal().string();
  }
  // A rotation without a pivot turns about the start TCP.
  for (std::size_t i = 0; i < f.hand.script.size(); ++i)
    if (!f.pivot_given[i]) f.hand.script[i].pivot_B = start_tcp.p;
  try {
    // The error names the first unit that breaks the fixture.
    if (f.path) {
      s.fixture = VirtualFixture(f.units, Quat(s.target.R), std::make_shared<Path>(*f.path));
    } else if (f.surface) {
      SurfaceSpec surface = *f.surface;
      surface.region = MeshRegionOf(surface.geom, surface.frame, *robot, s.target, r, "fixture.surface");
      s.fixture = VirtualFixture(f.units, Quat(s.target.R), std::make_shared<Surface>(surface));
    } else {
      s.fixture = VirtualFixture(f.units, Quat(s.target.R));
    }
    std::vector<Boundary> boundaries;
    for (std::size_t i = 0; i < f.boundaries.size(); ++i) {
      const std::string key = "fixture.boundaries[" + std::to_string(i) + "]";
      BoundarySpec b = f.boundaries[i];
      if (b.shape == BoundaryShape::kMesh) b.region = MeshRegionOf(b.geom, b.frame, *robot, s.target, r, key);
      else if (!b.geom.empty())
        r.Fail(key + ".geom", std::string("given for shape ") + ToString(b.shape), "shape: mesh with a geom, or no geom");
      boundaries.emplace_back(b, key);
    }
    if (!boundaries.empty()) s.fixture.SetBoundaries(std::move(boundaries));
  } catch (const ParameterError& e) {
    RefuseFixture(r, e);
  }
  try {
    s.fixture.set_error_angle(f.error_angle);
    s.fixture.set_orientation_error(f.orientation_error);
    {  // the TCP where the arm starts: forward kinematics at q0
      DataPtr d = robot->MakeData();
      const Transform T = ForwardKinematics(*robot, s.q0, d.get());
      const VirtualFixture::DMatrix D_C = s.fixture.D_C(Quat(T.R), Quat(s.target.R));
      if (const Path* path = s.fixture.path())
        s.fixture_D_start_B.push_back(Stack(path->Closest(T.p, ToPose(s.target)).tangent_B, Vec3::Zero()));
      if (const Surface* surface = s.fixture.surface()) {  // the tangent plane's two directions
        const Vec3 n = surface->Closest(T.p, ToPose(s.target)).normal_B, t = n.unitOrthogonal();
        s.fixture_D_start_B.push_back(Stack(t, Vec3::Zero()));
        s.fixture_D_start_B.push_back(Stack(n.cross(t), Vec3::Zero()));
      }
      for (int c = 0; c < D_C.cols(); ++c) s.fixture_D_start_B.push_back(Rotate6(T.R, D_C.col(c)));
    }
    s.law_name = f.law;
    s.law = f.law_def;
    s.law->Make(s.fixture, s.control);  // what only the law can check
  } catch (const ParameterError& e) {
    Refuse(r, e);
  }
  if (f.hand_enabled) s.hand = f.hand;
  s.loop.input_max_force_N = f.hand.effort.max_force_N;
  s.loop.input_max_torque_Nm = f.hand.effort.max_torque_Nm;
  if (!f.hand_replay_csv.empty()) {
    if (!f.hand_enabled)
      r.Fail("hand.replay", "given with hand.enabled: false", "a replay, or nobody holding the handle, not both");
    const fs::path path = PathBeside(file, f.hand_replay_csv);
    s.loop.hand_replay = ReadInputCsv(path.string(), robot->m()->opt.timestep, f.hand.effort, r);
    s.resolved["hand"]["replay"]["file"] = fs::absolute(path).lexically_normal().string();
  }
  s.record_ticks = f.record_ticks;
  s.record_format = f.record_format;
  s.robot = robot;
  return s;
}

}  // namespace

namespace {

// The names under `scenarios:` of a parsed file.
std::vector<std::string> NamesIn(const YAML::Node& root, const std::string& file) {
  std::vector<std::string> names;
  if (root.IsMap() && root["scenarios"]) {
    if (!root["scenarios"].IsMap())
      throw InputError(Where(Layer{root, file}, root["scenarios"]) + "scenarios: expected a map of named scenarios (allowed: name: {fields})");
    for (auto it = root["scenarios"].begin(); it != root["scenarios"].end(); ++it)
      names.push_back(it->first.as<std::string>());
  }
  return names;
}

}  // namespace

std::vector<std::string> ScenarioNames(const std::string& file) { return NamesIn(ParseFile(file), file); }

// control.plugin, from the layer that decides it, loaded (when the command
// line allows it) before the schema, which offers the registered laws to
// control.law, reads the scenario.
void LoadScenarioPlugin(const std::vector<Layer>& layers) {
  for (const Layer& l : layers) {
    // IsDefined first: a layer may be an undefined node, whose type throws.
    const YAML::Node control = l.node.IsDefined() && l.node.IsMap() ? l.node["control"] : YAML::Node();
    if (!control.IsDefined() || !control.IsMap() || !control["plugin"]) continue;
    const YAML::Node v = control["plugin"];
    if (!v.IsScalar() || v.Scalar().empty())
      throw InputError(Where(l, v) + "control.plugin: expected a path (allowed: a law plugin's .so, relative to the file)");
    const std::string path = fs::absolute(l.from_set ? fs::path(v.Scalar()) : fs::path(PathBeside(l.source, v.Scalar())))
                                 .lexically_normal()
                                 .string();
    LoadPlugin(path, Where(l, v) + "control.plugin");
    return;
  }
}

namespace {

// Two --set of one key with different values: which was meant cannot be
// told, so neither is taken (the same value twice is one setting). Each
// layer's source is the --set that made it.
void RefuseConflictingSets(std::vector<Layer>::const_iterator begin, std::vector<Layer>::const_iterator end) {
  std::map<std::string, std::pair<std::string, const Layer*>> seen;  // key -> (value, the layer that gave it)
  for (auto layer = begin; layer != end; ++layer)
    for (const auto& [key, node] : LeafNodes(layer->node)) {
      YAML::Emitter e;
      e << node;
      const auto [it, fresh] = seen.emplace(key, std::make_pair(std::string(e.c_str()), &*layer));
      if (!fresh && it->second.first != e.c_str())
        throw InputError(layer->source + ": " + key + " is also set by " + it->second.second->source +
                         " (allowed: each key once, or twice to the same value)");
    }
}

}  // namespace

Scenario LoadScenario(const std::string& file, const std::string& name,
                      const std::vector<std::string>& sets, const std::vector<Override>& first) {
  std::string file_sha256;
  const YAML::Node root = ParseFile(file, &file_sha256);
  if (!root.IsMap()) throw InputError(file + ":1: (top level): expected a map of scenario fields (allowed: see scenarios/README.md)");
  RequireKind(root, file, FileKind::kScenario);
  std::vector<Layer> layers;  // highest precedence first
  for (const Override& o : first) layers.push_back(SetOverride(o.assignment, o.flag));
  for (const std::string& set : sets) layers.push_back(SetOverride(set));
  RefuseConflictingSets(layers.end() - static_cast<std::ptrdiff_t>(sets.size()), layers.end());
  const std::vector<std::string> names = NamesIn(root, file);  // the file is read and parsed once
  std::string default_name = fs::path(file).stem().string();
  if (!names.empty()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    if (name.empty()) throw InputError(file + ": holds several scenarios; choose one with --name (allowed: " + list + ")");
    if (!root["scenarios"][name]) throw InputError(file + ": no scenario named '" + name + "' (allowed: " + list + ")");
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (k != "base" && k != "scenarios" && k != "kind")
        throw InputError(Where(Layer{root, file}, it->first) + k +
                         ": unknown key beside 'scenarios' (allowed: kind, base, scenarios)");
    }
    layers.push_back(Layer{root["scenarios"][name], file});
    if (root["base"]) layers.push_back(Layer{root["base"], file});
    default_name = name;
  } else if (!name.empty()) {
    throw InputError(file + ": holds a single scenario; --name " + name + " does not apply (allowed: no --name)");
  } else {
    layers.push_back(Layer{root, file});
  }
  {
    const std::size_t n_set = first.size() + sets.size();
    const std::vector<Layer> set_layers(layers.begin(), layers.begin() + static_cast<long>(n_set));
    const std::vector<Layer> file_layers(layers.begin() + static_cast<long>(n_set), layers.end());
    const std::vector<Layer> cal = CalibrationLayers(file, set_layers, file_layers);
    // A new vector, built by copy construction: vector::insert shifts by
    // assignment, and YAML::Node's operator= writes through to the node.
    std::vector<Layer> all(layers.begin(), layers.begin() + static_cast<long>(n_set));
    all.insert(all.end(), cal.begin(), cal.end());
    all.insert(all.end(), file_layers.begin(), file_layers.end());
    layers.swap(all);
  }

  LoadScenarioPlugin(layers);
  Scenario s = Resolve(file, layers, default_name);
  // A plugin's law: the resolved scenario names the plugin, absolutely (it
  // is written elsewhere), so that `vfsim run` on it (allowed) repeats the run.
  if (const RegisteredLaw* law = FindLaw(s.law_name); law && !law->plugin.empty()) {
    s.plugin_path = law->plugin;
    s.resolved["control"]["plugin"] = law->plugin;
    s.provenance.plugin_sha256 = Sha256File(law->plugin);
    s.provenance.plugin_built_for = LoadedPluginBuiltFor(law->plugin);
  }
  s.provenance.scenario_sha256 = file_sha256;
  s.provenance.model_sha256 = Sha256File(s.model_path);
  if (!s.tool_path.empty()) s.provenance.tool_sha256 = Sha256File(s.tool_path);
  return s;
}

std::shared_ptr<const RobotModel> LoadRobot(const Scenario& s) {
  if (s.robot) return s.robot;
  auto robot = std::make_shared<RobotModel>(s.model_path, s.tool_path, s.robot_names);
  if (s.ee_tcp) robot->SetEeTcp(*s.ee_tcp);
  if (!s.tissue.empty()) robot->SetTissue(s.tissue);
  return robot;
}

}  // namespace vfsim
