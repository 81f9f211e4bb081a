// One controller tick: fixture -> error -> law -> checks -> saturation.
#include "controller/admittance_controller.h"

#include "controller/boundary.h"
#include "controller/path.h"
#include "controller/surface.h"
#include "controller/units.h"

#include "controller/parameter_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace vfsim {

Vec6 SaturateTwist(const Vec6& twist, const TwistLimits& limits, bool* saturated) {
  const double v = twist.head<3>().norm();
  const double w = twist.tail<3>().norm();
  double scale = 1.0;
  if (v > limits.linear_mps) scale = limits.linear_mps / v;
  if (w * scale > limits.angular_radps) scale = limits.angular_radps / w;
  *saturated = scale < 1.0;
  return scale * twist;
}

Vec6 SaturateTwist(const Vec6& hand, const Vec6& compensation, const TwistLimits& limits, bool* saturated) {
  bool comp_scaled = false;
  const Vec6 c = SaturateTwist(compensation, limits, &comp_scaled);
  // The fixture's claim first: its largest share of a limit. The hand may
  // use the rest of each limit, L (1 - claim), so |s h + c| <= L in both
  // blocks; within that it passes unchanged (Eq. 18 exactly).
  const double claim = std::min(1.0, std::max(compensation.head<3>().norm() / limits.linear_mps,
                                              compensation.tail<3>().norm() / limits.angular_radps));
  const double room_v = limits.linear_mps * (1 - claim), room_w = limits.angular_radps * (1 - claim);
  const double v = hand.head<3>().norm(), w = hand.tail<3>().norm();
  double s = 1;
  if (v > room_v) s = room_v / v;
  if (w * s > room_w) s = room_w / w;
  *saturated = comp_scaled || s < 1;
  return s * hand + c;
}

Vec6 SafetyNet(const Vec6& twist, const Vec6& compensation, const TwistLimits& limits, bool* limited) {
  constexpr double kRounding = 1 + 1e-9;
  *limited = !(twist.head<3>().norm() <= limits.linear_mps * kRounding &&
               twist.tail<3>().norm() <= limits.angular_radps * kRounding);
  if (!*limited) return twist;
  bool saturated = false;
  return SaturateTwist(twist - compensation, compensation, limits, &saturated);
}

namespace {

bool QuaternionUsable(const Quat& q) { return std::abs(q.squaredNorm() - 1.0) < 1e-3; }

}  // namespace

bool Usable(const ControllerConfig& c) {
  const auto gains = [](const Vec6& g) { return g.allFinite() && (g.array() >= 0).all(); };
  return gains(c.gains.c_U) && gains(c.gains.c_V) && c.k_d >= 0 && c.k_d <= 1 && IsNonNegative(c.k_V_per_s) &&
         IsNonNegative(c.deadband.force_N) && IsNonNegative(c.deadband.torque_Nm) &&
         IsPositive(c.limits.linear_mps) && IsPositive(c.limits.angular_radps);
}

AdmittanceController::AdmittanceController(VirtualFixture fixture, const ControllerConfig& config)
    : fixture_(std::move(fixture)), config_(config), supervisor_(config.thresholds) {
  VFSIM_DEMAND(Usable(config_), "gains finite and >= 0, 0 <= k_d <= 1, limits > 0");
}

bool EvaluateFixture(const VirtualFixture& fixture, const Pose& tcp, const Pose& target, ProjectionPair* P,
                     DeviationError* error) {
  if (!fixture.Projections(tcp.q_B, target.q_B, P)) return false;
  std::array<Vec3, VirtualFixture::kMaxUnitsPerKind> axes_C;
  const int k = fixture.FixtureAxes_C(tcp.q_B, target.q_B, &axes_C);
  const Path* path = fixture.path();
  const Surface* surface = fixture.surface();
  if (path || surface) {
    // The path's closest point is the local centre, its tangent the one
    // linear unit: P_U's linear block t t^T in C, the error to that point.
    // A surface's likewise, its tangent plane the two: I - n n^T.
    const Mat3 R_C_B = tcp.q_B.toRotationMatrix().transpose();
    Mat3 P_lin;
    Vec3 centre_B;
    bool beyond_end = false;
    if (path) {
      const PathPoint c = path->Closest(tcp.p_B, target);
      const Vec3 t_C = R_C_B * c.tangent_B;
      P_lin = t_C * t_C.transpose();
      centre_B = c.point_B;
      beyond_end = c.beyond_end;
    } else {
      const SurfacePoint c = surface->Closest(tcp.p_B, target);
      const Vec3 n_C = R_C_B * c.normal_B;
      P_lin = Mat3::Identity() - n_C * n_C.transpose();
      centre_B = c.point_B;
    }
    P->P_U.topLeftCorner<3, 3>() = P_lin;
    P->P_V.topLeftCorner<3, 3>() = Mat3::Identity() - P_lin;
    *error = ComputeDeviationError(tcp, Pose{centre_B, target.q_B}, axes_C, k, *P);
    if (fixture.orientation_error() == OrientationError::kProjected) {  // the angular block as written
      ProjectionPair P_T;
      if (!fixture.Projections(target.q_B, target.q_B, &P_T)) return false;
      const DeviationError as_written = ComputeProjectedDeviationError(tcp, target, P_T);
      error->e_C.tail<3>() = as_written.e_C.tail<3>();
      error->e_V_C.tail<3>() = as_written.e_V_C.tail<3>();
      error->ori_rad = as_written.ori_rad;
    }
    if (beyond_end) {  // past an end: the whole way back to it
      error->e_V_C.head<3>() = error->e_C.head<3>();
      error->pos_m = error->e_C.head<3>().norm();
    }
  } else if (fixture.orientation_error() == OrientationError::kProjected) {
    ProjectionPair P_T;  // Eq. (2)-(4) as the fixture stands at the target, in its frame
    if (!fixture.Projections(target.q_B, target.q_B, &P_T)) return false;
    *error = ComputeProjectedDeviationError(tcp, target, P_T);
  } else {
    *error = ComputeDeviationError(tcp, target, axes_C, k, *P);
  }
  if (fixture.error_angle() == ErrorAngle::kHalf) {  // Eq. (13) read literally: phi is half the angle
    error->e_C.tail<3>() *= 0.5;
    error->e_V_C.tail<3>() *= 0.5;
    error->ori_rad *= 0.5;
  }
  return true;
}

TickOutput AdmittanceController::Tick(const TickInput& in) {
  TickOutput out;
  out.gamma_C = in.wrench_C;  // the raw wrench until it is checked
  if (!in.wrench_C.allFinite() || !in.tcp.p_B.allFinite() || !in.target.p_B.allFinite() ||
      !in.tcp.q_B.coeffs().allFinite() || !in.target.q_B.coeffs().allFinite()) {
    out.faults |= kFaultNonFiniteInput;
    return out;
  }
  if (!QuaternionUsable(in.tcp.q_B) || !QuaternionUsable(in.target.q_B)) {
    out.faults |= kFaultBadQuaternion;
    return out;
  }
  const Pose tcp{in.tcp.p_B, in.tcp.q_B.normalized()};
  const Pose target{in.target.p_B, in.target.q_B.normalized()};

  ProjectionPair P;  // Eq. (3)-(4), rotated into C this tick (Sec. 3)
  if (!EvaluateFixture(fixture_, tcp, target, &P, &out.error)) {
    out.faults |= kFaultDegenerateFixture;
    return out;
  }

  const Vec6 gamma = ApplyDeadband(config_.deadband, in.wrench_C);
  out.gamma_C = gamma;
  switch (config_.mode) {
    case CompensationMode::kNone: out.law = ActiveLaw::kNone; break;
    case CompensationMode::kManual: out.law = ActiveLaw::kManual; break;
    case CompensationMode::kAutonomous: out.law = ActiveLaw::kAutonomous; break;
    case CompensationMode::kCombined:
      out.law = supervisor_.Update(out.error.pos_m, out.error.ori_rad);
      break;
  }
  out.gamma_e_C = gamma;
  // The twist in two parts: the admittance's, and the compensation that has
  // priority under the limits (Eq. 18's k_V e_V; zero for the other laws).
  Vec6 hand = Vec6::Zero(), compensation = Vec6::Zero();
  switch (out.law) {
    case ActiveLaw::kNone:
      out.twist_law_C = GuidanceAdmittance(P, config_.gains, gamma);  // Eq. (6)
      break;
    case ActiveLaw::kManual: {
      Vec6 e_V = out.error.e_V_C;  // in Eq. (15)'s units
      if (config_.manual_error_units != ManualErrorUnits::kSi) e_V.head<3>() *= 1000;
      if (config_.manual_error_units == ManualErrorUnits::kMmDeg) e_V.tail<3>() *= kDegPerRad;
      const ManualCompensationStep step =  // Eq. (16)
          config_.manual_coupling == ManualCoupling::kCoupled
              ? ManualCompensation(P, config_.gains, config_.k_d, gamma, e_V, config_.deadband,
                                   config_.manual_projection)
              : ManualCompensationPerBlock(P, config_.gains, config_.k_d, gamma, e_V, config_.deadband,
                                           config_.manual_projection);
      out.twist_law_C = step.twist;
      out.gamma_e_C = step.gamma_e;
      break;
    }
    case ActiveLaw::kAutonomous:  // Eq. (18), as AutonomousCompensation, kept in its two parts
      hand = GuidanceAdmittance(P, config_.gains, gamma);
      compensation = config_.k_V_per_s * out.error.e_V_C;
      out.twist_law_C = hand + compensation;
      break;
  }
  if (out.law != ActiveLaw::kAutonomous) hand = out.twist_law_C;
  // The fixture's boundaries are the loop's, under every law (sim/closed_loop.h).
  if (!out.twist_law_C.allFinite()) {
    out.faults |= kFaultNonFiniteOutput;
    return out;
  }
  out.twist_cmd_C = SaturateTwist(hand, compensation, config_.limits, &out.saturated);
  bool compensation_scaled = false;  // the part of it with priority, as SaturateTwist kept it
  out.compensation_C = SaturateTwist(compensation, config_.limits, &compensation_scaled);
  return out;
}

}  // namespace vfsim
