// Spatial conventions for all of vfsim: the 6-vector order, the frames, and the
// fixed-size Eigen types the control laws use. This is the one place they are stated.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vfsim {

// ---------------------------------------------------------------------------
// 6-vector order: LINEAR FIRST, then angular, as in the paper.
//   wrench  gamma = [f; tau]       f in N,   tau in N*m      (Eq. 5)
//   twist   x_dot = [p_dot; omega] p_dot in m/s, omega in rad/s
//   error   e     = [e_p; e_r]     e_p in m, e_r in rad      (Eq. 14)
// MuJoCo's own spatial vectors (cvel, cfrc, mj_jac*'s stacking) are angular
// first; sim/ converts at the edge and nothing in controller/ sees them.
//
// Frames:
//   B    robot base = world frame of the simulation.
//   TCP  tool centre point frame, T_B_tcp = T_B_ee * T_ee_tcp (Eq. 9).
//   TAR  target frame T_B_tar, the centre of the virtual fixture (Sec. 4.1).
//   C    the CONTROL frame: origin at the TCP point, axes of the TCP frame.
//        Every 6-vector inside controller/ (gamma, x_dot, e, e_V, the columns
//        of D, P_U and P_V) is referred to the TCP point and expressed in C.
//        The paper measures forces "directly in the robot's end-effector
//        coordinate system" (Sec. 3) and gives the Eq. (7) gain components "in
//        the tool frame"; C is that frame. A twist in C maps to the base with
//        v_B = R_B_tcp v_C, omega_B = R_B_tcp omega_C.
// Names carry their frame: p_B_tcp (TCP position in B), q_B_tar (target
// orientation in B), wrench_C, twist_C.
// ---------------------------------------------------------------------------

constexpr double kPi = 3.14159265358979323846;

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;

// Rigid pose of a frame in the base: position (m) and unit quaternion.
struct Pose {
  Vec3 p_B = Vec3::Zero();     // origin in B (m)
  Quat q_B = Quat::Identity(); // orientation in B, unit quaternion (w, x, y, z)
};

inline Vec6 Stack(const Vec3& linear, const Vec3& angular) {
  Vec6 v;
  v << linear, angular;
  return v;
}

// A 6-vector re-expressed in another frame, both halves rotated by R_A_B
// (the reference point unchanged): v_A = [R v_B.lin; R v_B.ang].
inline Vec6 Rotate6(const Mat3& R_A_B, const Vec6& v_B) {
  return Stack(R_A_B * v_B.head<3>(), R_A_B * v_B.tail<3>());
}

}  // namespace vfsim
