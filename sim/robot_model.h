// The PA10-6C model as vfsim uses it: the MuJoCo model loaded with a tool in
// the handle's socket, every name it needs looked up and checked once, and the
// constants the rest of the program reads (Eq. 9's EE->TCP transform, the
// tool's mass and centre of mass for gravity compensation, the joint limits).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/spatial.h"
#include "sim/tissue.h"

namespace vfsim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Bad model input (missing file, MuJoCo compile error, a missing name): the
// message names the file and what is wrong.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One value per joint, base out: as many as the model's arm has (6 for the
// PA10, 7 for the Panda), at most kMaxJoints. The storage is fixed, so a
// vector never allocates in the loop.
constexpr int kMaxJoints = 8;
using VecJ = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;

// Rigid transform: T_A_B maps B coordinates to A: x_A = R x_B + p.
struct Transform {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  Transform operator*(const Transform& o) const { return {R * o.R, R * o.p + p}; }
  Transform Inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
};

// What vfsim looks up in a model by name (a scenario's robot.names; the
// defaults are models/pa10.xml's). Any MJCF arm of up to kMaxJoints hinge
// joints (its every degree of freedom; the count is the list's), each
// with a limited range and a motor with a ctrlrange, serves: a wrist F/T
// sensor as a force and a torque sensor on a site of the body the handle
// hangs from, the flange and grip sites, the handle body (which includes
// `tool.xml`, the tool's socket) and the joints' speed limits as a custom
// numeric (models/README.md).
struct RobotNames {
  std::vector<std::string> joints{"S1", "S2", "E1", "E2", "W1", "W2"};
  std::vector<std::string> actuators{"S1", "S2", "E1", "E2", "W1", "W2"};  // each drives its joint
  std::string flange_site = "flange";       // the flange: Eq. (9)'s EE frame
  std::string ft_site = "ft";               // the sensor's frame, on sensor_body
  std::string sensor_body = "tool_side";    // the body the sensor carries: the handle and its tool
  std::string handle_body = "handle";
  std::string grip_site = "grip";           // where the hand holds the handle
  std::string force_sensor = "ft_force", torque_sensor = "ft_torque";
  std::string speed_limits = "joint_speed_limit";  // a custom numeric: one limit per joint, rad/s
};

class RobotModel {
 public:
  // Loads `model_path` (MJCF). `tool_path`, if not empty, replaces the model's
  // `tool.xml` include. Throws ModelError naming the file, the element
  // missing or wrong and the scenario key that names it, on any problem.
  RobotModel(const std::string& model_path, const std::string& tool_path = "", RobotNames names = {});
  const RobotNames& names() const { return names_; }

  const mjModel* m() const { return model_.get(); }
  DataPtr MakeData() const;  // a fresh mjData at q = 0
  double timestep_s() const { return model_->opt.timestep; }  // the physics step
  // The whole of d's qpos (the model's order), for a view of the same model.
  std::vector<double> Positions(const mjData* d) const { return {d->qpos, d->qpos + model_->nq}; }

  // The arm's joints (the model's degrees of freedom), base out.
  int joints() const { return static_cast<int>(names_.joints.size()); }
  // Addresses, all checked at load.
  int qpos_adr(int j) const { return qpos_adr_[j]; }
  int dof_adr(int j) const { return dof_adr_[j]; }
  int actuator(int j) const { return actuator_[j]; }
  int flange_site() const { return flange_site_; }
  int ft_site() const { return ft_site_; }
  int grip_site() const { return grip_site_; }
  int handle_body() const { return handle_body_; }
  int force_sensor_adr() const { return force_adr_; }    // 3 values in sensordata
  int torque_sensor_adr() const { return torque_adr_; }  // 3 values in sensordata

  // Joint limits (rad, rad/s) and actuator torque limits (N m).
  const VecJ& q_min() const { return q_min_; }
  const VecJ& q_max() const { return q_max_; }
  const VecJ& qdot_max() const { return qdot_max_; }
  const VecJ& tau_max() const { return tau_max_; }

  // Eq. (9): T_EE_TCP, the TCP in the flange frame: from the tool's `tcp`
  // site, unless a scenario states it (the paper calibrated its own).
  const Transform& T_ee_tcp() const { return T_ee_tcp_; }
  void SetEeTcp(const Transform& T_ee_tcp);
  // T_FT_TCP and T_EE_FT for the sensor chain.
  const Transform& T_ft_tcp() const { return T_ft_tcp_; }
  // Mass (kg) and centre of mass (m, in the ft frame) of everything the sensor
  // carries: the handle and its tool.
  double tool_mass_kg() const { return tool_mass_kg_; }
  const Vec3& tool_com_ft() const { return tool_com_ft_; }

  // Tissue (sim/tissue.h): each geom's contact with the tool set from its
  // stiffness and damping (solref, solimp, condim 1, a priority above every
  // other geom's, so its values are the contact's). Throws TissueError naming
  // the entry for a geom the model lacks or one that touches nothing.
  void SetTissue(const std::vector<TissueSpec>& tissue);
  const std::vector<int>& tissue_geoms() const { return tissue_geoms_; }
  // The contact's inverse inertia the stiffness is set against: the tool
  // body's (the TCP site's) body_invweight0.
  double tool_invweight() const;

  const std::string& path() const { return path_; }
  // The model file's own disable flags: m() adds mjDSBL_CONTACT when no two
  // geoms can collide (nothing to find, the same physics, a cheaper step).
  int shipped_disableflags() const { return shipped_disableflags_; }
  // Every camera and light is fixed in the world body: their poses never
  // change from what the first mj_forward set, so a step need not recompute
  // them (mj_camlight).
  bool camlight_static() const { return camlight_static_; }

 private:
  // The constructor's steps: the MJCF with the tool staged in, the joints'
  // and actuators' addresses and limits, the named sites and sensors, and the
  // tool's constants (frames, mass, centre of mass).
  void Load(const std::string& model_path, const std::string& tool_path);
  void ReadJoints();
  void ReadSitesAndSensors();
  void ComputeToolConstants();

  std::string path_;
  RobotNames names_;
  ModelPtr model_;
  std::array<int, kMaxJoints> qpos_adr_{}, dof_adr_{}, actuator_{};
  int flange_site_ = -1, ft_site_ = -1, grip_site_ = -1, tcp_site_ = -1;
  int handle_body_ = -1, tool_side_body_ = -1;
  int force_adr_ = -1, torque_adr_ = -1;
  VecJ q_min_, q_max_, qdot_max_, tau_max_;
  Transform T_ee_tcp_, T_ft_tcp_, T_ee_ft_;
  double tool_mass_kg_ = 0;
  int shipped_disableflags_ = 0;
  bool camlight_static_ = false;
  Vec3 tool_com_ft_ = Vec3::Zero();
  std::vector<int> tissue_geoms_;
};

// A tissue entry the model cannot take: `index` is its place in the list.
class TissueError : public ModelError {
 public:
  TissueError(int index, const std::string& what) : ModelError(what), index(index) {}
  int index;
};

// The pose of a site in the base (world) frame, from mjData after kinematics.
Transform SiteTransform(const mjModel* m, const mjData* d, int site);
inline Pose ToPose(const Transform& T) { return Pose{T.p, Quat(T.R)}; }

}  // namespace vfsim
