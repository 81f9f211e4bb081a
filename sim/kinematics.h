// Kinematics on the MuJoCo model: the TCP pose and Jacobian, the map from a
// commanded TCP twist to joint velocities (damped least squares with joint
// speed and position limits), and numerical inverse kinematics from a seed.
#pragma once

#include <vector>

#include "sim/robot_model.h"

namespace vfsim {

// A Jacobian: six rows, one column per joint.
using MatJ = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

// Joint positions / velocities of the arm's joints from mjData.
VecJ JointPositions(const RobotModel& robot, const mjData* d);
VecJ JointVelocities(const RobotModel& robot, const mjData* d);
void SetJointPositions(const RobotModel& robot, const VecJ& q, mjData* d);

// T_B_tcp = T_B_ee T_ee_tcp (Eq. 9), after mj_kinematics.
inline Transform TcpTransform(const RobotModel& robot, const mjData* d) {
  return SiteTransform(robot.m(), d, robot.flange_site()) * robot.T_ee_tcp();
}

// J with [v_B; omega_B] = J qdot at the TCP point, linear rows first (MuJoCo's
// mj_jac gives jacp and jacr separately). Needs mj_kinematics and mj_comPos.
MatJ TcpJacobian(const RobotModel& robot, const mjData* d);
// T_B_tcp at joint angles q (rad); `scratch` gets q and its kinematics.
Transform ForwardKinematics(const RobotModel& robot, const VecJ& q, mjData* scratch);
// Positions, velocities and forces of d's state (mj_forward), e.g. before
// drawing a state that was never stepped.
void ComputeState(const RobotModel& robot, mjData* d);
// Every body's origin (the world's excepted), base frame, from d's
// kinematics (after ForwardKinematics or ComputeState).
std::vector<Vec3> BodyOrigins(const RobotModel& robot, const mjData* d);

struct DlsConfig {
  // qdot = J^T (J J^T + lambda^2 I)^-1 x. Damping fades in as the smallest singular value drops below the
  // threshold (Maciejewski & Klein's adaptive damping): lambda^2 =
  // (1 - (sigma_min / threshold)^2) lambda_max^2.
  double sigma_threshold = 0.04;
  double lambda_max = 0.04;
  // Approaching a joint limit, |qdot| <= gain * (distance to limit - margin):
  // the joint slows down exponentially and stops short of the limit.
  double limit_gain_per_s = 10.0;
  double limit_margin_rad = 0.01;
  // Redundancy (an arm of more than six joints): the DLS map alone gives the
  // smallest joint velocity for the twist and leaves the self-motion (the
  // elbow's swivel) to drift. Added in J's null space, each joint is pulled
  // toward the middle of its range at this rate: qdot += (I - J+ J) k (q_mid
  // - q), with J+ the damped inverse above, so the TCP's twist is unchanged
  // (to the damping). Unused on a six-joint arm, whose null space is empty.
  double null_space_gain_per_s = 1.0;
};

// Joint velocities (rad/s) for a base-frame TCP twist [v_B; omega_B]. The
// whole vector is scaled by one factor so that no joint exceeds its speed
// limit nor its approach bound near a position limit: the Cartesian direction
// is kept, and at a limit the arm stops rather than leave the fixture.
// What limited a joint-velocity command, for the run's safety record.
struct JointCommandReport {
  double sigma_min = 0;        // smallest singular value of J (m/rad or 1)
  bool damped = false;         // sigma_min below the threshold: DLS damping on
  bool speed_limited = false;  // scaled down for a joint's speed limit
  bool at_joint_limit = false; // scaled down approaching a position limit
  int limiting_joint = -1;     // the joint that set the scale, if any
};

VecJ TwistToJointVelocity(const RobotModel& robot, const MatJ& J, const Vec6& twist_B,
                           const VecJ& q, const DlsConfig& config, JointCommandReport* report = nullptr);

struct IkResult {
  VecJ q;
  bool converged = false;
  int iterations = 0;
  double pos_error_m = 0;
  double ori_error_rad = 0;
};

// The joint configuration that puts the TCP at T_B_tcp, by damped Newton
// iterations from `seed` (so it finds the branch the seed lies on), within the
// joint limits. `scratch` is any mjData of the model; its state is clobbered.
IkResult SolveIk(const RobotModel& robot, const Transform& T_B_tcp, const VecJ& seed,
                 mjData* scratch);

}  // namespace vfsim
