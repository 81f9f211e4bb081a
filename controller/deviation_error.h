// Deviation error of the TCP from the virtual fixture (Sec. 4.1, Eq. 10-14, 19).
//
// Convention. The paper's signs disagree: Eq. (10) e_p = p_TAR - p_TCP points
// from the TCP to the target, while Eq. (11) R_ERR = R_TAR^T R_TCP is the TCP
// relative to the target; and Eq. (12)-(13) read literally give half the angle.
// Here the error is the twist, in C, that carries the TCP onto its target in
// unit time:
//   e_p = R_B_tcp^T (p_B_tar - p_B_tcp)                       [m]   Eq. (10)
//   e_r = theta n,  R_B_tcp^T R_B_tar = Rot(n, theta),
//         theta = 2 atan2(|mu|, eta) in [0, pi]                [rad] Eq. (11)-(13)
// i.e. e_r is minus the rotation vector of Eq. (11)'s R_ERR, at its full angle.
// With this sign a commanded twist x_dot = k e (Eq. 18) makes both parts decay
// as exp(-k t). q and -q give the same e_r.
//
// Distance to the fixture, not to the target. Deviations inside U are not
// errors (Sec. 4.1). For the linear part, P_V e_p is the distance to the line
// or plane through p_TAR. For the angular part the allowed orientations are
// {Rot_B(a, phi) R_B_tar}; the error is the rotation to the nearest of them,
// found with a swing-twist split of R_B_tcp^T R_B_tar about the allowed axis:
//   k = 0: e_r = log(q_rel)                        (all rotation is error)
//   k = 1: q_rel = twist(a) * swing,  e_r = log(swing), perpendicular to a
//   k = 2: e_r = log(twist(a1 x a2))               (only the normal is error)
//   k = 3: e_r = 0
// so a 360-degree pivot about the allowed axis shows no error anywhere.
//
// The paper as written (OrientationError::kProjected): e_r is the rotation
// vector of the whole relative rotation, in the target frame, and Eq. (14)'s
// P_V is the fixture's as it stands at the target (S^a = {R_TAR^T a}); the
// result is carried into C. Where the tool has turned theta about an allowed
// axis a and tilted delta about b (perpendicular to a), the turn leaks into
// e_V: by the inverse Jacobian of the log map,
//   e_Vr = delta (theta/2)/sin(theta/2) * (b turned -theta/2 about a),
// so its component along b, what restores the tilt, is delta (theta/2)
// cot(theta/2), zero at the half-turn, and the rest points across it.
#pragma once

#include <cmath>
#include <limits>

#include <array>

#include "controller/spatial.h"
#include "controller/virtual_fixture.h"

namespace vfsim {

// Rotation vector theta n of a unit quaternion (the log map), theta in [0, pi].
// q and -q give the same vector; at theta = pi (to within 2e-12 rad), where
// both +n and -n are valid, n's first component above 1e-9 in size is positive.
Vec3 RotationVector(const Quat& q);

// The twist of q about the unit axis a: the rotation t about a nearest to q,
// with q = t * s and s free of rotation about a (s_vec . a = 0). Identity when
// q is a half-turn about an axis perpendicular to a, where every t is nearest.
Quat TwistAbout(const Quat& q, const Vec3& a);

// e_r in C for the relative rotation q_rel = q_B_tcp^-1 q_B_tar (in C) and the
// fixture's k allowed axes in C (unit vectors, linearly independent).
Vec3 OrientationError_C(const Quat& q_rel, const std::array<Vec3, 3>& axes_C, int k);

struct DeviationError {
  Vec6 e_C = Vec6::Zero();    // [e_p; e_r] to the fixture, in C (m, rad)
  Vec6 e_V_C = Vec6::Zero();  // Eq. (14): e_V = P_V e, in C (m, rad)
  double pos_m = 0;           // Eq. (19): |e_Vp| (m)
  double ori_rad = 0;         // Eq. (19): |e_Vr| (rad)

  // What a law that does not report its error leaves in TickOutput: both
  // magnitudes -infinity, which no error is. Any other value a law assigns is
  // a report, zero included, and a NaN is a report the loop counts as a
  // mismatch (it differs from every measured error), never as "not reported".
  static DeviationError NotReported() {
    DeviationError e;
    e.pos_m = e.ori_rad = -std::numeric_limits<double>::infinity();
    return e;
  }
  bool reported() const { return !(std::isinf(pos_m) && pos_m < 0 && std::isinf(ori_rad) && ori_rad < 0); }
};

// Eq. (10)-(14), (19). tcp and target poses in B with unit quaternions;
// axes_C from VirtualFixture::FixtureAxes_C; P from VirtualFixture::Projections.
DeviationError ComputeDeviationError(const Pose& tcp, const Pose& target,
                                     const std::array<Vec3, 3>& axes_C, int k,
                                     const ProjectionPair& P);

// Eq. (10)-(14) as written (OrientationError::kProjected): e as above (the
// whole rotation in e_r), e_V = R P_V^TAR R^T e with P_V^TAR the fixture's
// projections in the target frame (VirtualFixture::Projections at the target
// orientation) and R = blockdiag(R_B_tcp^T R_B_tar) carrying the target frame
// into C. Equal to ComputeDeviationError with k = 0 when P_T has no angular unit.
DeviationError ComputeProjectedDeviationError(const Pose& tcp, const Pose& target, const ProjectionPair& P_T);

}  // namespace vfsim
