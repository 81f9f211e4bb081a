// Deviation error, Eq. (10)-(14) and (19); conventions in the header.
#include "controller/deviation_error.h"

#include <cmath>

namespace vfsim {

Vec3 RotationVector(const Quat& q_in) {
  double w = q_in.w();
  Vec3 v = q_in.vec();
  // Double cover: pick the representative with w >= 0 (theta <= pi); within
  // rounding of a half turn, where +n and -n are both right, one sign rule.
  if (std::abs(w) < 1e-12) {
    w = std::abs(w);
    for (int i = 0; i < 3; ++i) {
      if (std::abs(v[i]) > 1e-9) {
        if (v[i] < 0) v = -v;
        break;
      }
    }
  } else if (w < 0) {
    w = -w;
    v = -v;
  }
  const double s = v.norm();  // sin(theta / 2)
  if (s < 1e-12) return (2.0 / w) * v;  // theta -> 0: theta n = 2 v / w
  const double theta = 2.0 * std::atan2(s, w);
  return (theta / s) * v;
}

Quat TwistAbout(const Quat& q, const Vec3& a) {
  // t* q has scalar part w cos(phi/2) + (v.a) sin(phi/2), largest (and its
  // vector part free of a) at tan(phi/2) = (v.a) / w.
  const double along = q.vec().dot(a);
  const double norm = std::hypot(q.w(), along);
  if (norm < 1e-12) return Quat::Identity();
  return Quat(q.w() / norm, along * a.x() / norm, along * a.y() / norm, along * a.z() / norm);
}

Vec3 OrientationError_C(const Quat& q_rel, const std::array<Vec3, 3>& axes_C, int k) {
  switch (k) {
    case 0:
      return RotationVector(q_rel);
    case 1: {
      const Quat swing = TwistAbout(q_rel, axes_C[0]).conjugate() * q_rel;
      return RotationVector(swing);
    }
    case 2: {
      const Vec3 normal = axes_C[0].cross(axes_C[1]).normalized();
      return RotationVector(TwistAbout(q_rel, normal));
    }
    default:
      return Vec3::Zero();
  }
}

DeviationError ComputeDeviationError(const Pose& tcp, const Pose& target,
                                     const std::array<Vec3, 3>& axes_C, int k,
                                     const ProjectionPair& P) {
  DeviationError out;
  const Quat q_rel = tcp.q_B.conjugate() * target.q_B;  // R_B_tcp^T R_B_tar, in C
  out.e_C.head<3>() = tcp.q_B.conjugate() * (target.p_B - tcp.p_B);  // Eq. (10)
  out.e_C.tail<3>() = OrientationError_C(q_rel, axes_C, k);           // Eq. (11)-(13)
  out.e_V_C = P.P_V * out.e_C;                                         // Eq. (14)
  out.pos_m = out.e_V_C.head<3>().norm();                              // Eq. (19)
  out.ori_rad = out.e_V_C.tail<3>().norm();
  return out;
}

DeviationError ComputeProjectedDeviationError(const Pose& tcp, const Pose& target, const ProjectionPair& P_T) {
  DeviationError out;
  const Quat q_rel = tcp.q_B.conjugate() * target.q_B;  // R_B_tcp^T R_B_tar = R_ERR^T, in C
  out.e_C.head<3>() = tcp.q_B.conjugate() * (target.p_B - tcp.p_B);  // Eq. (10)
  // Eq. (11)-(13): -log(R_ERR), the sign of Eq. (10). Its coordinates are the
  // same in C and in the target frame (the axis is R_ERR's fixed vector).
  out.e_C.tail<3>() = RotationVector(q_rel);
  const Mat3 R_C_T = q_rel.toRotationMatrix();  // target frame -> C
  Mat6 R = Mat6::Zero();
  R.topLeftCorner<3, 3>() = R_C_T;
  R.bottomRightCorner<3, 3>() = R_C_T;
  out.e_V_C = R * (P_T.P_V * (R.transpose() * out.e_C));  // Eq. (14), in the target frame, carried into C
  out.pos_m = out.e_V_C.head<3>().norm();                 // Eq. (19)
  out.ori_rad = out.e_V_C.tail<3>().norm();
  return out;
}

}  // namespace vfsim
