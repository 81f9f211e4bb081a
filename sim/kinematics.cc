// TCP kinematics, the twist-to-joint-velocity map and inverse kinematics.
#include "sim/kinematics.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "controller/deviation_error.h"

namespace vfsim {

VecJ JointPositions(const RobotModel& robot, const mjData* d) {
  VecJ q(robot.joints());
  for (int j = 0; j < robot.joints(); ++j) q[j] = d->qpos[robot.qpos_adr(j)];
  return q;
}

VecJ JointVelocities(const RobotModel& robot, const mjData* d) {
  VecJ qdot(robot.joints());
  for (int j = 0; j < robot.joints(); ++j) qdot[j] = d->qvel[robot.dof_adr(j)];
  return qdot;
}

void SetJointPositions(const RobotModel& robot, const VecJ& q, mjData* d) {
  for (int j = 0; j < robot.joints(); ++j) d->qpos[robot.qpos_adr(j)] = q[j];
}

MatJ TcpJacobian(const RobotModel& robot, const mjData* d) {
  const mjModel* m = robot.m();
  // mj_jac writes 3 x nv row-major blocks; nv == joints() is checked at load.
  const int n = robot.joints();
  mjtNum jacp[3 * kMaxJoints], jacr[3 * kMaxJoints];
  const Vec3 p_tcp = TcpTransform(robot, d).p;  // a point rigid with the flange's body
  mj_jac(m, d, jacp, jacr, p_tcp.data(), m->site_bodyid[robot.flange_site()]);
  MatJ J(6, n);
  for (int r = 0; r < 3; ++r)
    for (int j = 0; j < n; ++j) {
      J(r, j) = jacp[r * n + robot.dof_adr(j)];
      J(3 + r, j) = jacr[r * n + robot.dof_adr(j)];
    }
  return J;
}

namespace {

// Damped least squares, qdot = J^T (J J^T + lambda^2 I)^-1 x: the same map as
// V diag(s / (s^2 + lambda^2)) U^T x from the SVD, at a tenth of its cost. The
// smallest singular value, which sets lambda, comes from inverse iteration on
// the Cholesky factor of J J^T (its smallest eigenvalue is sigma_min^2).
// `null_target`, if given (an arm of more than six joints), is a joint
// velocity whose null-space part is added: (I - J+ J) null_target.
VecJ DampedLeastSquares(const MatJ& J, const Vec6& x, double sigma_threshold, double lambda_max,
                        double* sigma_min = nullptr, const VecJ* null_target = nullptr) {
  const Mat6 JJt = J * J.transpose();
  double sigma_min_sq = 0;  // if J J^T is not positive definite: singular
  const Eigen::LLT<Mat6> llt(JJt);
  if (llt.info() == Eigen::Success) {
    Vec6 v = Vec6::Constant(1.0 / std::sqrt(6.0));
    double growth = 0;
    for (int i = 0; i < 12; ++i) {
      const Vec6 w = llt.solve(v);
      growth = w.norm();
      v = w / growth;
    }
    sigma_min_sq = 1.0 / growth;
  }
  if (sigma_min) *sigma_min = std::sqrt(sigma_min_sq);
  const double threshold_sq = sigma_threshold * sigma_threshold;
  const double lambda_sq =
      sigma_min_sq < threshold_sq ? (1 - sigma_min_sq / threshold_sq) * lambda_max * lambda_max : 0;
  const Eigen::LLT<Mat6> damped(JJt + lambda_sq * Mat6::Identity());
  if (!null_target) return J.transpose() * damped.solve(x);
  const Vec6 x_null = J * *null_target;  // the part of it the TCP would feel
  return J.transpose() * damped.solve(x - x_null) + *null_target;
}

}  // namespace

VecJ TwistToJointVelocity(const RobotModel& robot, const MatJ& J, const Vec6& twist_B,
                           const VecJ& q, const DlsConfig& c, JointCommandReport* report) {
  double sigma_min = 0;
  VecJ centre;
  if (J.cols() > 6 && c.null_space_gain_per_s > 0)
    centre = c.null_space_gain_per_s * (0.5 * (robot.q_min() + robot.q_max()) - q);
  const VecJ qdot = DampedLeastSquares(J, twist_B, c.sigma_threshold, c.lambda_max, &sigma_min,
                                       centre.size() ? &centre : nullptr);
  JointCommandReport r;
  r.sigma_min = sigma_min;
  r.damped = sigma_min < c.sigma_threshold;
  // One scale for the whole vector, so the TCP keeps the commanded direction:
  // clamping a joint alone would steer the tool off the virtual fixture.
  double scale = 1.0;
  for (int j = 0; j < qdot.size(); ++j) {
    const double room_up = std::max(0.0, robot.q_max()[j] - c.limit_margin_rad - q[j]);
    const double room_down = std::max(0.0, q[j] - (robot.q_min()[j] + c.limit_margin_rad));
    const double approach = c.limit_gain_per_s * (qdot[j] > 0 ? room_up : room_down);
    const double bound = std::min(robot.qdot_max()[j], approach);
    const double speed = std::abs(qdot[j]);
    if (speed * scale > bound) {
      scale = bound / speed;
      r.limiting_joint = j;
      r.at_joint_limit = approach < robot.qdot_max()[j];
      r.speed_limited = !r.at_joint_limit;
    }
  }
  if (report) *report = r;
  return scale * qdot;
}

IkResult SolveIk(const RobotModel& robot, const Transform& T_target, const VecJ& seed,
                 mjData* d) {
  const mjModel* m = robot.m();
  IkResult r;
  r.q = seed;
  for (r.iterations = 0; r.iterations < 200; ++r.iterations) {
    SetJointPositions(robot, r.q, d);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const Transform T = TcpTransform(robot, d);
    Vec6 error;  // the base-frame twist from the TCP to the target
    error.head<3>() = T_target.p - T.p;
    error.tail<3>() = RotationVector(Quat(T_target.R * T.R.transpose()));
    r.pos_error_m = error.head<3>().norm();
    r.ori_error_rad = error.tail<3>().norm();
    if (r.pos_error_m < 1e-10 && r.ori_error_rad < 1e-10) {
      r.converged = true;
      break;
    }
    // Newton steps, damped near singularities, at most 0.2 rad per joint.
    VecJ step = DampedLeastSquares(TcpJacobian(robot, d), error, 0.05, 0.05);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.2) step *= 0.2 / largest;
    r.q = (r.q + step).cwiseMax(robot.q_min()).cwiseMin(robot.q_max());
  }
  return r;
}

Transform ForwardKinematics(const RobotModel& robot, const VecJ& q, mjData* scratch) {
  SetJointPositions(robot, q, scratch);
  mj_kinematics(robot.m(), scratch);
  return TcpTransform(robot, scratch);
}

void ComputeState(const RobotModel& robot, mjData* d) { mj_forward(robot.m(), d); }

std::vector<Vec3> BodyOrigins(const RobotModel& robot, const mjData* d) {
  std::vector<Vec3> origins;
  for (int b = 1; b < robot.m()->nbody; ++b) origins.emplace_back(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  return origins;
}

}  // namespace vfsim
