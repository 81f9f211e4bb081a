// Loading and checking the PA10-6C model.
#include "sim/robot_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>

namespace vfsim {
namespace {

// MuJoCo's default warning handler prints and appends to MUJOCO_LOG.TXT in the
// working directory. Warnings are counted in mjData::warning, which the run
// checks, so the process-wide handler only keeps them out of stray files.
void QuietWarning(const char*) {}

// MuJoCo's errors are fatal and cannot unwind through its C code. vfsim checks
// its inputs before they reach MuJoCo; should one get through anyway, say so
// plainly (MuJoCo's default asks to "Press Enter") and exit as an internal error.
void FatalError(const char* msg) {
  std::fprintf(stderr, "vfsim: internal error: MuJoCo: %s\n", msg);
  std::exit(1);
}

// A path MuJoCo can open as a file: an existing regular file (a directory
// opens as a stream, then makes MuJoCo fail fatally).
bool IsReadableFile(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && std::ifstream(path).good();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!IsReadableFile(path) || !in) throw ModelError(path + ": cannot read the tool file (not a readable file)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `key`: the robot.names key that names the element, for the message.
int Id(const mjModel* m, int type, const char* what, const std::string& name, const std::string& path,
       const std::string& key) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw ModelError(path + ": the model has no " + what + " named '" + name + "'" +
                     (key.empty() ? " (the tool's TCP site: models/README.md)" : " (robot.names." + key + ")"));
  return id;
}

}  // namespace

Transform SiteTransform(const mjModel*, const mjData* d, int site) {
  Transform T;
  for (int r = 0; r < 3; ++r) {
    T.p[r] = d->site_xpos[3 * site + r];
    for (int c = 0; c < 3; ++c) T.R(r, c) = d->site_xmat[9 * site + 3 * r + c];
  }
  return T;
}

RobotModel::RobotModel(const std::string& model_path, const std::string& tool_path, RobotNames names)
    : path_(model_path), names_(std::move(names)) {
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    mju_user_warning = QuietWarning;
    mju_user_error = FatalError;
  });
  Load(model_path, tool_path);
  ReadJoints();
  ReadSitesAndSensors();
  ComputeToolConstants();
}

void RobotModel::Load(const std::string& model_path, const std::string& tool_path) {
  if (!IsReadableFile(model_path))
    throw ModelError(model_path + ": cannot read the model file (not a readable file)");
  // The tool replaces the model's `tool.xml` include through a virtual file
  // system (the VFS is looked up before the disk). mjVFS is ~2 MB: heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (!tool_path.empty()) {
    const std::string text = ReadFile(tool_path);
    if (mj_makeEmptyFileVFS(vfs.get(), "tool.xml", static_cast<int>(text.size())) != 0)
      throw ModelError(tool_path + ": cannot stage the tool file");
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "tool.xml")], text.data(), text.size());
  }
  char error[1024] = "";
  model_.reset(mj_loadXML(model_path.c_str(), vfs.get(), error, sizeof error));
  mj_deleteVFS(vfs.get());
  if (!model_) {
    throw ModelError(model_path + (tool_path.empty() ? "" : " with tool " + tool_path) + ": " +
                     error);
  }
  // No geom may touch another (every contype & conaffinity pair is 0, no
  // explicit <pair>): the collision pass can find nothing, yet costs ~5 % of a
  // step (its broad phase runs anyway). Skipped; the physics is the same.
  shipped_disableflags_ = model_->opt.disableflags;
  int contype = 0, conaffinity = 0;
  for (int g = 0; g < model_->ngeom; ++g) contype |= model_->geom_contype[g], conaffinity |= model_->geom_conaffinity[g];
  if ((contype & conaffinity) == 0 && model_->npair == 0) model_->opt.disableflags |= mjDSBL_CONTACT;
  // Cameras and lights fixed in the world (the scene's): the loop's steps skip
  // recomputing their poses, 2 % of a run; any other keeps mj_camlight.
  camlight_static_ = true;
  for (int c = 0; c < model_->ncam; ++c)
    camlight_static_ &= model_->cam_bodyid[c] == 0 && model_->cam_mode[c] == mjCAMLIGHT_FIXED;
  for (int l = 0; l < model_->nlight; ++l)
    camlight_static_ &= model_->light_bodyid[l] == 0 && model_->light_mode[l] == mjCAMLIGHT_FIXED;
}

void RobotModel::ReadJoints() {
  const mjModel* m = model_.get();
  const std::string& p = path_;
  const RobotNames& n = names_;
  const int count = joints();
  if (count < 1 || count > kMaxJoints || n.actuators.size() != n.joints.size())
    throw ModelError(p + ": robot.names lists " + std::to_string(count) + " joints and " +
                     std::to_string(n.actuators.size()) + " actuators (allowed: 1 to " +
                     std::to_string(kMaxJoints) + " joints, one actuator each)");
  for (VecJ* v : {&q_min_, &q_max_, &qdot_max_, &tau_max_}) v->resize(count);
  for (int j = 0; j < count; ++j) {
    const std::string& name = n.joints[j];
    const std::string key = "joints[" + std::to_string(j) + "]";
    const int joint = Id(m, mjOBJ_JOINT, "joint", name, p, key);
    if (m->jnt_type[joint] != mjJNT_HINGE) throw ModelError(p + ": joint " + name + " is not a hinge");
    if (!m->jnt_limited[joint]) throw ModelError(p + ": joint " + name + " has no range");
    qpos_adr_[j] = m->jnt_qposadr[joint];
    dof_adr_[j] = m->jnt_dofadr[joint];
    q_min_[j] = m->jnt_range[2 * joint];
    q_max_[j] = m->jnt_range[2 * joint + 1];
    actuator_[j] = Id(m, mjOBJ_ACTUATOR, "actuator", n.actuators[j], p, "actuators[" + std::to_string(j) + "]");
    if (m->actuator_trnid[2 * actuator_[j]] != joint || !m->actuator_ctrllimited[actuator_[j]])
      throw ModelError(p + ": actuator " + n.actuators[j] + " must drive joint " + name + " with a ctrlrange");
    tau_max_[j] = std::min(-m->actuator_ctrlrange[2 * actuator_[j]],
                           m->actuator_ctrlrange[2 * actuator_[j] + 1]);
  }
  for (int j = 0; j < count; ++j)
    for (int k = 0; k < j; ++k)
      if (dof_adr_[j] == dof_adr_[k])
        throw ModelError(p + ": robot.names.joints names joint " + n.joints[j] + " twice");
  // The joints named must be all the model moves: a free body or a gripper's
  // fingers would move unseen by the kinematics and the servo.
  if (m->nq != count || m->nv != count)
    throw ModelError(p + ": robot.names lists " + std::to_string(count) + " joints, the model has " +
                     std::to_string(m->nv) + " degrees of freedom (allowed: an arm whose every degree of "
                     "freedom is one of robot.names.joints)");

  const int speed = Id(m, mjOBJ_NUMERIC, "custom numeric", n.speed_limits, p, "speed_limits");
  if (m->numeric_size[speed] != count)
    throw ModelError(p + ": numeric '" + n.speed_limits + "' needs " + std::to_string(count) +
                     " values, one per joint");
  for (int j = 0; j < count; ++j) qdot_max_[j] = m->numeric_data[m->numeric_adr[speed] + j];
}

void RobotModel::ReadSitesAndSensors() {
  const mjModel* m = model_.get();
  const std::string& p = path_;
  const RobotNames& n = names_;
  flange_site_ = Id(m, mjOBJ_SITE, "site", n.flange_site, p, "flange_site");
  tcp_site_ = Id(m, mjOBJ_SITE, "site", "tcp", p, "");  // only for T_ee_tcp
  ft_site_ = Id(m, mjOBJ_SITE, "site", n.ft_site, p, "ft_site");
  grip_site_ = Id(m, mjOBJ_SITE, "site", n.grip_site, p, "grip_site");
  handle_body_ = Id(m, mjOBJ_BODY, "body", n.handle_body, p, "handle_body");
  tool_side_body_ = Id(m, mjOBJ_BODY, "body", n.sensor_body, p, "sensor_body");
  if (m->site_bodyid[ft_site_] != tool_side_body_)
    throw ModelError(p + ": site '" + n.ft_site + "' must be on body '" + n.sensor_body + "', the sensor's child");
  const int force = Id(m, mjOBJ_SENSOR, "sensor", n.force_sensor, p, "force_sensor");
  const int torque = Id(m, mjOBJ_SENSOR, "sensor", n.torque_sensor, p, "torque_sensor");
  if (m->sensor_type[force] != mjSENS_FORCE || m->sensor_type[torque] != mjSENS_TORQUE ||
      m->sensor_objid[force] != ft_site_ || m->sensor_objid[torque] != ft_site_)
    throw ModelError(p + ": sensors '" + n.force_sensor + "' and '" + n.torque_sensor +
                     "' must be force and torque sensors on site '" + n.ft_site + "'");
  force_adr_ = m->sensor_adr[force];
  torque_adr_ = m->sensor_adr[torque];
}

void RobotModel::ComputeToolConstants() {
  const mjModel* m = model_.get();
  // The constants: the tool is rigid on the flange, so any configuration does.
  DataPtr d = MakeData();
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());
  const Transform T_B_ee = SiteTransform(m, d.get(), flange_site_);
  const Transform T_B_ft = SiteTransform(m, d.get(), ft_site_);
  const Transform T_B_tcp = SiteTransform(m, d.get(), tcp_site_);
  T_ee_ft_ = T_B_ee.Inverse() * T_B_ft;
  SetEeTcp(T_B_ee.Inverse() * T_B_tcp);
  tool_mass_kg_ = m->body_subtreemass[tool_side_body_];
  const Vec3 com_B(d->subtree_com[3 * tool_side_body_], d->subtree_com[3 * tool_side_body_ + 1],
                   d->subtree_com[3 * tool_side_body_ + 2]);
  tool_com_ft_ = T_B_ft.Inverse().R * com_B + T_B_ft.Inverse().p;
}

void RobotModel::SetEeTcp(const Transform& T_ee_tcp) {
  T_ee_tcp_ = T_ee_tcp;
  T_ft_tcp_ = T_ee_ft_.Inverse() * T_ee_tcp;
}

DataPtr RobotModel::MakeData() const {
  DataPtr d(mj_makeData(model_.get()));
  if (!d) throw std::bad_alloc();
  return d;
}

double RobotModel::tool_invweight() const { return model_->body_invweight0[2 * model_->site_bodyid[tcp_site_]]; }

void RobotModel::SetTissue(const std::vector<TissueSpec>& tissue) {
  mjModel* m = model_.get();
  int priority = 0;
  for (int g = 0; g < m->ngeom; ++g) priority = std::max(priority, m->geom_priority[g]);
  tissue_geoms_.clear();
  for (std::size_t i = 0; i < tissue.size(); ++i) {
    const int index = static_cast<int>(i);
    const int g = mj_name2id(m, mjOBJ_GEOM, tissue[i].geom.c_str());
    if (g < 0) throw TissueError(index, path_ + ": the model has no geom named '" + tissue[i].geom + "'");
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0)
      throw TissueError(index, path_ + ": geom '" + tissue[i].geom +
                                   "' touches nothing (contype and conaffinity 0): give it the tool's class");
    if (m->body_weldid[m->geom_bodyid[g]] == m->body_weldid[m->site_bodyid[tcp_site_]])
      throw TissueError(index, path_ + ": geom '" + tissue[i].geom + "' is part of the tool");
    const std::array<double, 2> ref = TissueSolref(tissue[i], tool_invweight());
    m->geom_solref[mjNREF * g] = ref[0];
    m->geom_solref[mjNREF * g + 1] = ref[1];
    const double imp[mjNIMP] = {kTissueImpedance, kTissueImpedance, 0.001, 0.5, 2};
    for (int k = 0; k < mjNIMP; ++k) m->geom_solimp[mjNIMP * g + k] = imp[k];
    m->geom_condim[g] = 1;
    m->geom_priority[g] = priority + 1;
    m->geom_margin[g] = 0;
    m->geom_gap[g] = 0;
    tissue_geoms_.push_back(g);
  }
}

}  // namespace vfsim
