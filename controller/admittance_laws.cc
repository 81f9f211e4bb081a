// The admittance laws, Eq. (5)-(7) and (15)-(18).
#include "controller/admittance_laws.h"

namespace vfsim {

AdmittanceGains AdmittanceGains::Scalar(double c_U, double c_V) {
  return AdmittanceGains{Vec6::Constant(c_U), Vec6::Constant(c_V)};
}

AdmittanceGains AdmittanceGains::LinearAngular(double c_U_linear, double c_U_angular,
                                               double c_V) {
  AdmittanceGains gains;
  gains.c_U << Vec3::Constant(c_U_linear), Vec3::Constant(c_U_angular);
  gains.c_V = Vec6::Constant(c_V);
  return gains;
}

Vec6 IsotropicAdmittance(double c, const Vec6& gamma) { return c * gamma; }  // Eq. (5)

Vec6 GuidanceAdmittance(const ProjectionPair& P, const AdmittanceGains& gains,
                        const Vec6& gamma) {
  // Eq. (6), with Eq. (7)'s diagonal matrices acting component-wise.
  const Vec6 in_U = P.P_U * gamma;
  const Vec6 in_V = P.P_V * gamma;
  return gains.c_U.cwiseProduct(in_U + gains.c_V.cwiseProduct(in_V));
}

ManualCompensationStep ManualCompensation(const ProjectionPair& P, const AdmittanceGains& gains,
                                          double k_d, const Vec6& gamma, const Vec6& e_V) {
  ManualCompensationStep out;
  const Vec6 gamma_U = P.P_U * gamma;
  out.D_e = (1.0 - k_d) * gamma_U + k_d * gamma.norm() * e_V;  // Eq. (15)

  out.filtered = e_V.dot(gamma) < 0;  // Eq. (17)
  out.gamma_e = out.filtered ? gamma_U : gamma;

  // Eq. (16) with P_Ue = Ran(D_e), a rank-one projection (or zero).
  const double D_e_norm = out.D_e.norm();
  Vec6 in_Ue = Vec6::Zero();
  if (D_e_norm > 0) {
    const Vec6 d = out.D_e / D_e_norm;
    in_Ue = d * d.dot(out.gamma_e);
  }
  const Vec6 in_Ve = out.gamma_e - in_Ue;  // P_Ve = I - P_Ue
  out.twist = gains.c_U.cwiseProduct(in_Ue + gains.c_V.cwiseProduct(in_Ve));
  return out;
}

ManualCompensationStep ManualCompensationPerBlock(const ProjectionPair& P, const AdmittanceGains& gains,
                                                  double k_d, const Vec6& gamma, const Vec6& e_V) {
  ManualCompensationStep out;
  for (int block = 0; block < 2; ++block) {
    // The block alone: zero the other half of every input.
    Vec6 mask = Vec6::Zero();
    mask.segment<3>(3 * block).setOnes();
    ProjectionPair Pb;
    Pb.P_U = mask.asDiagonal() * P.P_U;
    Pb.P_V = mask.asDiagonal() * P.P_V;
    const ManualCompensationStep s =
        ManualCompensation(Pb, gains, k_d, gamma.cwiseProduct(mask), e_V.cwiseProduct(mask));
    out.twist.segment<3>(3 * block) = s.twist.segment<3>(3 * block);
    out.gamma_e.segment<3>(3 * block) = s.gamma_e.segment<3>(3 * block);
    out.D_e.segment<3>(3 * block) = s.D_e.segment<3>(3 * block);
    out.filtered = out.filtered || s.filtered;
  }
  return out;
}

Vec6 AutonomousCompensation(const ProjectionPair& P, const AdmittanceGains& gains,
                            double k_V, const Vec6& gamma, const Vec6& e_V) {
  return GuidanceAdmittance(P, gains, gamma) + k_V * e_V;  // Eq. (18)
}

}  // namespace vfsim
