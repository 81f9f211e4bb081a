// Tissue: geoms of the scene the tool can touch, their contact set from a
// physical stiffness and damping, and the wrench the contact puts on the tool.
//
// MuJoCo's soft contact has no stiffness in N/m: with solref = (-k, -b) and a
// constant impedance d (solimp d0 = dmax = d), a contact at rest holds
// f = k r / ((1 - d) A), r its depth and A the contact's inverse inertia
// (efc_diagApprox: the tool body's body_invweight0), and damps
// f = b v / ((1 - d) A) (MuJoCo's mj_makeImpedance; sim/README.md, "Tissue").
// SetTissue inverts that, so the contact at rest is the spring K r of the
// scenario's stiffness. In motion the contact force is
// f = (1 - d)(K r + B v) + d (the force that would stop the tool dead), so
// d is small: the contact is the spring and damper, not a wall the servo
// pushes against. The contact is frictionless (condim 1: wet tissue).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "controller/enum_names.h"
#include "controller/spatial.h"

namespace vfsim {

struct TissueSpec {
  std::string geom;                  // the scene's geom (a box, a mesh...), collidable with the tool's
  double stiffness_N_per_m = 1000;   // the contact's spring at rest
  double damping_Ns_per_m = 0;
};

// What a law is given while the tool touches tissue: the sensor's reading,
// the hand's and the tissue's wrench summed (a real robot's), or the hand's
// alone, the true contact wrench taken out (an oracle no real sensor is).
enum class TissueSeen { kSum, kHandOnly };
VFSIM_ENUM_NAMES(TissueSeen, kTissueSeenNames, {TissueSeen::kSum, "sum"}, {TissueSeen::kHandOnly, "hand_only"})

// The impedance vfsim gives a tissue contact: constant and small (MuJoCo's
// default, 0.9 to 0.95, makes a contact 90 % rigid against a push).
inline constexpr double kTissueImpedance = 0.01;

// solref (-k, -b) for a physical stiffness and damping on a body of inverse
// inertia `invweight` (body_invweight0's translational part).
inline std::array<double, 2> TissueSolref(const TissueSpec& t, double invweight) {
  const double scale = (1 - kTissueImpedance) * invweight;
  return {-t.stiffness_N_per_m * scale, -t.damping_Ns_per_m * scale};
}

// The tissue's contact on the tool: the wrench on it (base frame, the torque
// about `about_B`) summed over every contact of a tissue geom, and the
// deepest of them (m, 0 without contact). Reads efc_force: call after
// mj_step2 (or mj_forward), before the next mj_step1 rebuilds the contacts.
struct TissueContact {
  Vec6 wrench_B = Vec6::Zero();
  double depth_m = 0;
  int contacts = 0;
};
TissueContact TissueContactNow(const mjModel* m, const mjData* d, const std::vector<int>& tissue_geoms,
                               const Vec3& about_B);

}  // namespace vfsim
