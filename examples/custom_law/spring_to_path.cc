// The spring-to-fixture law.
#include "spring_to_path.h"

#include "controller/admittance_laws.h"
#include "controller/parameter_check.h"

using vfsim::Vec6;

SpringToPath::SpringToPath(const vfsim::VirtualFixture& fixture, const vfsim::ControllerConfig& config,
                           const SpringParams& p)
    : fixture_(fixture), config_(config), p_(p) {
  if (p.max_pull_mps > config.limits.linear_mps)
    throw vfsim::ParameterError("control.spring_to_path.max_pull_mps", "above control.limits.linear_mps",
                                "at most the linear twist limit");
}

vfsim::TickOutput SpringToPath::Tick(const vfsim::TickInput& in) {
  vfsim::TickOutput out;
  if (!in.wrench_C.allFinite() || !in.tcp.p_B.allFinite() || !in.target.p_B.allFinite()) {
    out.faults |= vfsim::kFaultNonFiniteInput;
    return out;
  }
  vfsim::ProjectionPair P;
  if (!vfsim::EvaluateFixture(fixture_, in.tcp, in.target, &P, &out.error)) {
    out.faults |= vfsim::kFaultDegenerateFixture;
    return out;
  }
  out.gamma_C = out.gamma_e_C = vfsim::ApplyDeadband(config_.deadband, in.wrench_C);
  const Vec6 hand = vfsim::GuidanceAdmittance(P, config_.gains, out.gamma_C);  // Eq. (6)
  Vec6 pull = p_.stiffness_per_s * out.error.e_V_C;                            // the spring
  const double v = pull.head<3>().norm();
  if (v > p_.max_pull_mps) pull *= p_.max_pull_mps / v;  // capped, direction kept
  out.law = vfsim::ActiveLaw::kAutonomous;  // the nearest of the paper's modes, for the logs
  out.twist_law_C = hand + pull;
  // The pull keeps priority under the twist limits, as Eq. (18)'s does.
  out.twist_cmd_C = vfsim::SaturateTwist(hand, pull, config_.limits, &out.saturated);
  return out;
}
