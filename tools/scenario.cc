// The scenario schema: every field, its default, unit and bounds.
#include "tools/scenario.h"

#include <algorithm>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "sim/kinematics.h"

namespace vfsim {

namespace fs = std::filesystem;

std::string ModelsDir() {
  if (const char* env = std::getenv("VFSIM_MODELS")) return env;
  return VFSIM_SOURCE_DIR "/models";
}

Mat3 RpyToMatrix(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Vec3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Vec3::UnitX()))
      .toRotationMatrix();
}

namespace {

constexpr double kDeg = kPi / 180;

// A scenario file is a few kB: this is far above any real one.
constexpr std::streamoff kMaxFileBytes = 1 << 20;

YAML::Node ParseFile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in || fs::is_directory(file)) throw InputError(file + ": cannot read the scenario file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > kMaxFileBytes)
    throw InputError(file + ": " + std::to_string(size) + " bytes (allowed: a scenario file of at most 1 MiB)");
  in.seekg(0);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), size);
  if (text.find('\0') != std::string::npos) {
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find('\0')), '\n');
    throw InputError(file + ":" + std::to_string(line) + ": a NUL byte (allowed: a YAML text file)");
  }
  return LoadYaml(text, file, true);
}

Vec3 V3(const Eigen::VectorXd& v) { return Vec3(v[0], v[1], v[2]); }
Eigen::VectorXd X(std::initializer_list<double> v) {
  Eigen::VectorXd x(v.size());
  int i = 0;
  for (double d : v) x[i++] = d;
  return x;
}

// {p_mm: [x, y, z], rpy_deg: [roll, pitch, yaw]} -> T_B_frame.
Transform ReadPose(ScenarioReader r, const Eigen::VectorXd& p_mm, const Eigen::VectorXd& rpy_deg) {
  Transform T;
  T.p = V3(r.Numbers("p_mm", p_mm, -3000, 3000, "mm")) / 1000;
  T.R = RpyToMatrix(V3(r.Numbers("rpy_deg", rpy_deg, -360, 360, "deg")) * kDeg);
  r.Finish();
  return T;
}

std::string ResolveTool(ScenarioReader& r) {
  const std::string tool = r.Text("tool", "none");
  if (tool == "none") return "";
  const fs::path given = tool.size() > 4 && tool.substr(tool.size() - 4) == ".xml"
                             ? fs::path(tool)
                             : fs::path("tools") / (tool + ".xml");
  const fs::path path = given.is_absolute() ? given : fs::path(ModelsDir()) / given;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    std::string names = "none";
    for (const auto& e : fs::directory_iterator(fs::path(ModelsDir()) / "tools", ec))
      if (e.path().extension() == ".xml") names += ", " + e.path().stem().string();
    r.Fail("tool", "no tool file " + path.string(), names + ", or a path to an .xml file");
  }
  return path.string();
}

VirtualUnit ReadUnit(ScenarioReader r, int index) {
  VirtualUnit u;
  u.kind = r.Choice("kind", "linear", {"linear", "angular"}) == "linear" ? UnitKind::kLinear : UnitKind::kAngular;
  const std::string frame = r.Choice("frame", "base", {"base", "target", "tcp"});
  u.frame = frame == "base" ? UnitFrame::kBase : frame == "target" ? UnitFrame::kTarget : UnitFrame::kTcp;
  if (!r.Has("direction")) r.Fail("direction", "missing", "a 3-vector in the unit's frame");
  u.direction = V3(r.Numbers("direction", X({0, 0, 0}), -1e6, 1e6, ""));
  u.name = r.Text("name", (u.kind == UnitKind::kLinear ? "l" : "a") + std::to_string(index + 1));
  r.Finish();
  return u;
}

HandSegment ReadSegment(ScenarioReader item, const Vec3& start_tcp_B) {
  HandSegment s;
  const std::string kind = item.SingleKey({"stroke", "rotate", "hold", "push"});
  ScenarioReader r = item.Child(kind);
  if (kind == "stroke") {
    s.motion = HandMotion::kStroke;
    s.direction_B = V3(r.Numbers("direction", X({0, 1, 0}), -1e6, 1e6, ""));
    if (s.direction_B.norm() < 1e-9) r.Fail("direction", "zero length", "a non-zero 3-vector in the base frame");
    s.amplitude_m = r.Number("amplitude_mm", 150, -2000, 2000, "mm") / 1000;
    if (s.amplitude_m == 0) r.Fail("amplitude_mm", "zero", "non-zero, -2000 .. 2000 mm");
    s.speed_mps = r.Number("speed_mps", 0.05, 1e-4, 2, "m/s");
    s.count = static_cast<int>(r.Integer("count", 1, 1, 1000));
  } else if (kind == "rotate") {
    s.motion = HandMotion::kRotate;
    s.axis_B = V3(r.Numbers("axis", X({0, 0, 1}), -1e6, 1e6, ""));
    if (s.axis_B.norm() < 1e-9) r.Fail("axis", "zero length", "a non-zero 3-vector in the base frame");
    const auto pivot = r.OptionalNumbers("pivot_mm", 3, -3000, 3000, "mm");
    s.pivot_B = pivot ? Vec3(V3(*pivot) / 1000) : start_tcp_B;
    s.angle_rad = r.Number("angle_deg", 360, -3600, 3600, "deg") * kDeg;
    if (s.angle_rad == 0) r.Fail("angle_deg", "zero", "non-zero, -3600 .. 3600 deg");
    s.angular_speed_radps = r.Number("angular_speed_dps", 30, 0.01, 720, "deg/s") * kDeg;
    s.count = static_cast<int>(r.Integer("count", 1, 1, 1000));
  } else {
    s.motion = kind == "hold" ? HandMotion::kHold : HandMotion::kPush;
    s.duration_s = r.Number("duration_s", 1, 1e-3, 36000, "s");
    if (kind == "push") {
      s.wrench_B = Stack(V3(r.Numbers("force_N", X({0, 0, 0}), -2000, 2000, "N")),
                         V3(r.Numbers("torque_Nm", X({0, 0, 0}), -100, 100, "N m")));
    }
  }
  r.Finish();
  item.Finish();
  return s;
}

void ReadControl(ScenarioReader r, ControllerConfig* c) {
  const std::string mode = r.Choice("mode", "none", {"none", "manual", "autonomous", "combined"});
  c->mode = mode == "none"     ? CompensationMode::kNone
            : mode == "manual" ? CompensationMode::kManual
            : mode == "autonomous" ? CompensationMode::kAutonomous
                                   : CompensationMode::kCombined;
  const double c_U_lin = r.Number("c_U_linear", 0.005, 0, 1, "(m/s)/N");
  const double c_U_ang = r.Number("c_U_angular", 0.5, 0, 1, "(rad/s)/(N m)");
  const double c_V = r.Number("c_V", 0, 0, 1, "");
  c->gains = AdmittanceGains::LinearAngular(c_U_lin, c_U_ang, c_V);
  if (auto C_U = r.OptionalNumbers("C_U", 6, 0, 100, "per component, Eq. 7")) c->gains.c_U = *C_U;
  if (auto C_V = r.OptionalNumbers("C_V", 6, 0, 1, "per component, Eq. 7")) c->gains.c_V = *C_V;
  c->k_d = r.Number("k_d", 0.9, 0, 1, "");
  c->manual_coupling = r.Choice("manual_coupling", "coupled", {"coupled", "per_block"}) == "coupled"
                           ? ManualCoupling::kCoupled
                           : ManualCoupling::kPerBlock;
  const std::string units = r.Choice("manual_error_units", "si", {"si", "mm_rad", "mm_deg"});
  c->manual_error_units = units == "si" ? ManualErrorUnits::kSi
                          : units == "mm_rad" ? ManualErrorUnits::kMmRad
                                              : ManualErrorUnits::kMmDeg;
  c->k_V_per_s = r.Number("k_V", 5, 0, 1000, "1/s");
  ScenarioReader db = r.Child("deadband");
  c->deadband.force_N = db.Number("force_N", ControllerConfig{}.deadband.force_N, 0, 50, "N");
  c->deadband.torque_Nm = db.Number("torque_Nm", ControllerConfig{}.deadband.torque_Nm, 0, 5, "N m");
  db.Finish();
  ScenarioReader t = r.Child("thresholds");
  c->thresholds.pos_manual_m = t.Number("pos_manual_mm", 2, 0, 1000, "mm") / 1000;
  c->thresholds.pos_autonomous_m = t.Number("pos_autonomous_mm", 1, 0, 1000, "mm") / 1000;
  c->thresholds.ori_manual_rad = t.Number("ori_manual_deg", 2, 0, 180, "deg") * kDeg;
  c->thresholds.ori_autonomous_rad = t.Number("ori_autonomous_deg", 1, 0, 180, "deg") * kDeg;
  try {
    Validate(c->thresholds);
  } catch (const std::invalid_argument& e) {
    t.Fail("pos_autonomous_mm", "each autonomous threshold must be below its manual one", e.what());
  }
  t.Finish();
  ScenarioReader l = r.Child("limits");
  c->limits.linear_mps = l.Number("linear_mps", 0.1, 1e-4, 5, "m/s");
  c->limits.angular_radps = l.Number("angular_radps", 0.5, 1e-4, 10, "rad/s");
  l.Finish();
  r.Finish();
}

HandSpec ReadHand(ScenarioReader r, const Vec3& start_tcp_B) {
  HandSpec h;
  for (ScenarioReader& item : r.List("script")) h.script.push_back(ReadSegment(item, start_tcp_B));
  ScenarioReader i = r.Child("impedance");
  h.impedance.stiffness_N_per_m = i.Number("stiffness_N_per_m", 300, 1, 1e5, "N/m");
  h.impedance.damping_Ns_per_m = i.Number("damping_Ns_per_m", 20, 0, 1e4, "N s/m");
  h.impedance.rot_stiffness_Nm_per_rad = i.Number("rot_stiffness_Nm_per_rad", 3, 0.01, 1e3, "N m/rad");
  h.impedance.rot_damping_Nms_per_rad = i.Number("rot_damping_Nms_per_rad", 0.2, 0, 1e2, "N m s/rad");
  i.Finish();
  ScenarioReader p = r.Child("imperfections");
  HandImperfections& m = h.imperfections;
  m.off_axis_force_N = p.Number("off_axis_force_N", 0.5, 0, 50, "N");
  m.off_axis_torque_Nm = p.Number("off_axis_torque_Nm", 0.05, 0, 5, "N m");
  const Eigen::VectorXd drift = p.Numbers("drift_hz", X({0.1, 0.5}), 0.001, 5, "Hz");
  const Eigen::VectorXd tremor = p.Numbers("tremor_hz", X({8, 12}), 0.1, 50, "Hz");
  m.drift_hz_min = drift[0], m.drift_hz_max = drift[1];
  m.tremor_hz_min = tremor[0], m.tremor_hz_max = tremor[1];
  if (drift[0] > drift[1]) p.Fail("drift_hz", "minimum above maximum", "[min, max]");
  if (tremor[0] > tremor[1]) p.Fail("tremor_hz", "minimum above maximum", "[min, max]");
  m.tremor_force_N = p.Number("tremor_force_N", 0.2, 0, 20, "N");
  m.tremor_torque_Nm = p.Number("tremor_torque_Nm", 0.01, 0, 2, "N m");
  m.variation = p.Number("variation", 0.1, 0, 0.9, "fraction");
  p.Finish();
  ScenarioReader e = r.Child("effort");
  HandEffort& ef = h.effort;
  const HandEffort def;
  ef.max_force_N = e.Number("max_force_N", def.max_force_N, 1, 200, "N");
  ef.max_torque_Nm = e.Number("max_torque_Nm", def.max_torque_Nm, 0.05, 10, "N m");
  ef.max_lead_m = e.Number("max_lead_mm", def.max_lead_m * 1e3, 1, 500, "mm") / 1e3;
  ef.max_lead_rad = e.Number("max_lead_deg", def.max_lead_rad / kDeg, 1, 180, "deg") * kDeg;
  ef.wrist_share = e.Number("wrist_share", def.wrist_share, 0, 1, "fraction");
  ef.bias_fraction = e.Number("bias_fraction", def.bias_fraction, 0, 1, "fraction of the push");
  ef.bias_direction_B = V3(e.Numbers("bias_direction", def.bias_direction_B, -1e6, 1e6, ""));
  if (ef.bias_direction_B.norm() < 1e-9) e.Fail("bias_direction", "zero length", "a non-zero 3-vector in the base frame");
  e.Finish();
  r.Finish();
  return h;
}

void ReadSensor(ScenarioReader r, SensorConfig* c) {
  c->force_noise_N = r.Number("force_noise_N", 1.0 / 8, 0, 100, "N");
  c->torque_noise_Nm = r.Number("torque_noise_Nm", 1.0 / 376, 0, 10, "N m");
  c->force_offset_N = r.Number("force_offset_N", 2, 0, 100, "N");
  c->torque_offset_Nm = r.Number("torque_offset_Nm", 0.05, 0, 10, "N m");
  c->force_resolution_N = r.Number("force_resolution_N", 1.0 / 8, 0, 10, "N");
  c->torque_resolution_Nm = r.Number("torque_resolution_Nm", 1.0 / 376, 0, 1, "N m");
  c->force_range_N = r.Number("force_range_N", 290, 1, 1e5, "N");
  c->torque_range_Nm = r.Number("torque_range_Nm", 10, 0.1, 1e4, "N m");
  c->tare_s = r.Number("tare_s", 0.2, 0, 10, "s");
  c->lowpass_hz = r.Number("lowpass_hz", 0, 0, 700, "Hz (0: off)");
  c->gravity_compensation = r.Bool("gravity_compensation", true);
  r.Finish();
}

// `calibration: {file, experiment}` in the scenario's own file: the fitted
// values (tools/calibration.h) become two layers, the experiment's over the
// shared ones, below --set and above the file. A key the calibration sets may
// not be set in the file as well: one source for each value.
std::vector<Layer> CalibrationLayers(const std::string& file, const std::vector<Layer>& file_layers) {
  YAML::Node scratch(YAML::NodeType::Map);
  ScenarioReader top(file_layers, "", scratch);
  if (!top.Has("calibration")) return {};
  ScenarioReader c = top.Child("calibration");
  const std::string given = c.Text("file", "");
  const std::string experiment = c.Text("experiment", "");
  if (given.empty()) c.Fail("file", "missing", "a fit written by vfsim calibrate, relative to the scenario file");
  if (experiment.empty()) c.Fail("experiment", "missing", "an experiment named in the fit's `experiments`");
  c.Finish();
  const fs::path path = fs::path(given).is_absolute() ? fs::path(given) : fs::path(file).parent_path() / given;
  const YAML::Node fit = ParseFile(path.string());
  const Layer whole{fit, path.string()};
  ScenarioReader fr({whole}, "", scratch);
  for (const char* k : {"shared", "experiments", "residuals", "checks"}) fr.Skip(k);
  fr.Integer("evaluations", 0, 0, 1L << 40);
  fr.Text("command", "");
  fr.Number("objective", 0, 0, 1e300, "");
  fr.Finish();
  std::string names;
  const YAML::Node exps = fit["experiments"];
  if (exps.IsMap())
    for (auto it = exps.begin(); it != exps.end(); ++it) names += (names.empty() ? "" : ", ") + it->first.as<std::string>();
  if (!exps.IsMap() || !exps[experiment])
    c.Fail("experiment", "'" + experiment + "' is not in " + path.string(), names.empty() ? "none" : names);
  std::vector<Layer> layers{Layer{exps[experiment], path.string()}, Layer{fit["shared"], path.string()}};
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

}  // namespace

std::vector<std::string> ScenarioNames(const std::string& file) {
  const YAML::Node root = ParseFile(file);
  std::vector<std::string> names;
  if (root.IsMap() && root["scenarios"]) {
    if (!root["scenarios"].IsMap())
      throw InputError(Where(Layer{root, file}, root["scenarios"]) + "scenarios: expected a map of named scenarios (allowed: name: {fields})");
    for (auto it = root["scenarios"].begin(); it != root["scenarios"].end(); ++it)
      names.push_back(it->first.as<std::string>());
  }
  return names;
}

Scenario LoadScenario(const std::string& file, const std::string& name,
                      const std::vector<std::string>& sets, const std::vector<Override>& first) {
  const YAML::Node root = ParseFile(file);
  if (!root.IsMap()) throw InputError(file + ":1: (top level): expected a map of scenario fields (allowed: see scenarios/README.md)");
  std::vector<Layer> layers;  // highest precedence first
  for (const Override& o : first) layers.push_back(SetOverride(o.assignment, o.flag));
  for (const std::string& set : sets) layers.push_back(SetOverride(set));
  const std::vector<std::string> names = ScenarioNames(file);
  std::string default_name = fs::path(file).stem().string();
  if (!names.empty()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    if (name.empty()) throw InputError(file + ": holds several scenarios; choose one with --name (allowed: " + list + ")");
    if (!root["scenarios"][name]) throw InputError(file + ": no scenario named '" + name + "' (allowed: " + list + ")");
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (k != "base" && k != "scenarios")
        throw InputError(Where(Layer{root, file}, it->first) + k + ": unknown key beside 'scenarios' (allowed: base, scenarios)");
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
    const std::vector<Layer> file_layers(layers.begin() + static_cast<long>(n_set), layers.end());
    const std::vector<Layer> cal = CalibrationLayers(file, file_layers);
    // A new vector, built by copy construction: vector::insert shifts by
    // assignment, and YAML::Node's operator= writes through to the node.
    std::vector<Layer> all(layers.begin(), layers.begin() + static_cast<long>(n_set));
    all.insert(all.end(), cal.begin(), cal.end());
    all.insert(all.end(), file_layers.begin(), file_layers.end());
    layers.swap(all);
  }

  Scenario s;
  s.file = file;
  s.resolved = YAML::Node(YAML::NodeType::Map);
  ScenarioReader r(layers, "", s.resolved);
  r.Skip("calibration");  // read above; the resolved scenario holds its values instead
  s.name = r.Text("name", default_name);
  s.duration_s = r.Number("duration_s", 20, 0.01, 36000, "s");
  s.seed = static_cast<std::uint64_t>(r.Integer("seed", 1, 0, (1L << 53)));

  ScenarioReader robot = r.Child("robot");
  const std::string model = robot.Text("model", "pa10.xml");
  s.model_path = fs::path(model).is_absolute() ? model : (fs::path(ModelsDir()) / model).string();
  s.tool_path = ResolveTool(robot);
  if (robot.Has("ee_tcp")) s.ee_tcp = ReadPose(robot.Child("ee_tcp"), X({0, 0, 0}), X({0, 0, 0}));
  std::shared_ptr<RobotModel> model_ptr;
  try {
    model_ptr = LoadRobot(s);
  } catch (const ModelError& e) {
    robot.Fail("model", e.what(), "an MJCF file of the PA10-6C; see models/README.md");
  }
  robot.Finish();

  s.target = ReadPose(r.Child("target"), X({621, 0, 548}), X({-90, 0, -90}));
  ScenarioReader start = r.Child("start");
  const Eigen::VectorXd seed_deg = start.Numbers("ik_seed_deg", X({0, 15, 100, 0, -25, -90}), -360, 360, "deg");
  const std::optional<Eigen::VectorXd> joints = start.OptionalNumbers("joints_deg", 6, -360, 360, "deg");
  Transform start_tcp = s.target;
  DataPtr scratch = model_ptr->MakeData();
  if (joints) {
    if (start.Has("tcp")) start.Fail("tcp", "give the start as joints_deg or as tcp, not both", "one of them");
    s.q0 = *joints * kDeg;
    for (int j = 0; j < kNumJoints; ++j)
      if (s.q0[j] < model_ptr->q_min()[j] || s.q0[j] > model_ptr->q_max()[j])
        start.Fail("joints_deg", std::string("joint ") + RobotModel::kJointNames[j] + " outside its range",
                   "within the model's joint limits");
    SetJointPositions(*model_ptr, s.q0, scratch.get());
    mj_kinematics(model_ptr->m(), scratch.get());
    start_tcp = TcpTransform(*model_ptr, scratch.get());
  } else {
    if (start.Has("tcp")) start_tcp = ReadPose(start.Child("tcp"), X({621, 0, 548}), X({-90, 0, -90}));
    const IkResult ik = SolveIk(*model_ptr, start_tcp, Vec6j(seed_deg * kDeg), scratch.get());
    if (!ik.converged && !start.Has("tcp"))  // the start is the target
      r.Fail("target", "the target pose is out of reach (the start defaults to it) from start.ik_seed_deg",
             "a TCP pose the arm reaches within its joint limits");
    if (!ik.converged)
      start.Fail("tcp", "the start pose is out of reach from start.ik_seed_deg",
                 "a TCP pose the arm reaches within its joint limits");
    s.q0 = ik.q;
  }
  start.Finish();
  // The target must be reachable too: the fixture is centred on it.
  if (!SolveIk(*model_ptr, s.target, s.q0, scratch.get()).converged)
    r.Fail("target", "the target pose is out of reach", "a TCP pose the arm reaches within its joint limits");

  ScenarioReader fixture = r.Child("fixture");
  std::vector<ScenarioReader> unit_readers = fixture.List("units");
  for (std::size_t i = 0; i < unit_readers.size(); ++i)
    s.units.push_back(ReadUnit(unit_readers[i], static_cast<int>(i)));
  // Unit by unit, so the error points at the one that breaks the fixture.
  for (std::size_t i = 0; i < s.units.size(); ++i) {
    try {
      VirtualFixture check(std::vector<VirtualUnit>(s.units.begin(), s.units.begin() + i + 1), Quat(s.target.R));
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();  // "...: what (allowed: ...)"
      const auto cut = msg.rfind(" (allowed: ");
      unit_readers[i].Fail("direction", msg.substr(0, cut),
                           cut == std::string::npos ? "" : msg.substr(cut + 11, msg.size() - cut - 12));
    }
  }
  ScenarioReader bound = fixture.Child("bound");
  const LoopConfig loop_defaults;
  s.loop.bound_pos_m = bound.Number("pos_mm", loop_defaults.bound_pos_m * 1000, 1e-3, 10000, "mm") / 1000;
  s.loop.bound_ori_rad = bound.Number("ori_deg", loop_defaults.bound_ori_rad / kDeg, 1e-3, 180, "deg") * kDeg;
  bound.Finish();
  s.loop.stop_on_violation = fixture.Bool("stop_on_violation", loop_defaults.stop_on_violation);
  fixture.Finish();

  ReadControl(r.Child("control"), &s.control);

  ScenarioReader hand = r.Child("hand");
  // Read (and checked) either way: a disabled hand may still carry a fit's values.
  const bool hand_enabled = hand.Bool("enabled", true);
  HandSpec hand_spec = ReadHand(hand, start_tcp.p);
  if (hand_enabled) s.hand = std::move(hand_spec);

  ReadSensor(r.Child("sensor"), &s.loop.sensor);
  ScenarioReader servo = r.Child("servo");
  s.loop.servo.bandwidth_hz = servo.Number("bandwidth_hz", 50, 0.1, 500, "Hz");
  s.loop.servo.integral_corner_hz = servo.Number("integral_corner_hz", 10, 0, 100, "Hz");
  s.loop.servo.velocity_scale_error = servo.Number("velocity_scale_error", 0, 0, 0.5, "fraction");
  servo.Finish();
  ScenarioReader loop = r.Child("loop");
  s.loop.control_rate_hz = loop.Number("control_rate_hz", 200, 1, 1538, "Hz");
  s.loop.settle_s = loop.Number("settle_s", 0.1, 0, 10, "s");
  s.loop.fault_stop_s = loop.Number("fault_stop_s", 0.5, 0, 10, "s");
  s.loop.command_delay_steps =
      static_cast<int>(loop.Integer("command_delay_steps", LoopConfig{}.command_delay_steps, 0, 1538));
  try {
    Validate(s.loop, model_ptr->m());
  } catch (const std::invalid_argument& e) {
    loop.Fail("control_rate_hz", e.what(), "a whole number of Hz up to the physics rate");
  }
  loop.Finish();
  ScenarioReader record = r.Child("record");
  s.record_ticks = record.Bool("ticks", true);
  record.Finish();
  ScenarioReader faults = r.Child("faults");
  s.loop.inject.sensor_nan_at_s = faults.Number("sensor_nan_at_s", -1, -1, 36000, "s (-1: never)");
  s.loop.inject.qvel_nan_at_s = faults.Number("qvel_nan_at_s", -1, -1, 36000, "s (-1: never)");
  s.loop.inject.sensor_saturate_at_s = faults.Number("sensor_saturate_at_s", -1, -1, 36000, "s (-1: never)");
  s.loop.inject.target_jump_at_s = faults.Number("target_jump_at_s", -1, -1, 36000, "s (-1: never)");
  s.loop.inject.target_jump_m = V3(faults.Numbers("target_jump_mm", X({0, 0, 0}), -2000, 2000, "mm")) / 1000;
  faults.Finish();
  r.Finish();
  return s;
}

std::shared_ptr<RobotModel> LoadRobot(const Scenario& s) {
  auto robot = std::make_shared<RobotModel>(s.model_path, s.tool_path);
  if (s.ee_tcp) robot->SetEeTcp(*s.ee_tcp);
  return robot;
}

}  // namespace vfsim
