// The controller interface: what any virtual-fixture law sees at a 200 Hz tick
// and what it returns. The paper's laws (AdmittanceController) implement it,
// and so can a user's (examples/custom_law/); the closed loop in sim/ only
// knows this interface. A law may keep state between ticks (Sec. 6's
// supervisor does); Tick must not allocate or throw: a fault is a bit in the
// output, with a zero commanded twist.
#pragma once

#include <cstdint>

#include "controller/compensation_supervisor.h"
#include "controller/deviation_error.h"
#include "controller/spatial.h"

namespace vfsim {

// Faults of one tick, as bits. Any fault gives a zero commanded twist.
enum TickFault : std::uint32_t {
  kFaultNone = 0,
  kFaultNonFiniteInput = 1u << 0,      // a NaN or Inf in the wrench or the poses
  kFaultBadQuaternion = 1u << 1,       // an orientation far from unit length
  kFaultDegenerateFixture = 1u << 2,   // units in different frames became dependent
  kFaultNonFiniteOutput = 1u << 3,     // the law produced a NaN or Inf
};

struct TickInput {
  Pose tcp;                       // T_B_tcp (Eq. 9)
  Pose target;                    // T_B_tar
  Vec6 wrench_C = Vec6::Zero();   // gamma at the TCP, in C: [f (N); tau (N m)]
  double t_s = 0;                 // run time of the tick (s)
};

struct TickOutput {
  ActiveLaw law = ActiveLaw::kNone;        // the mode that ran this tick (a custom law picks the nearest)
  DeviationError error;                    // Eq. (10)-(14), (19): the run's metrics are made of it
  Vec6 gamma_C = Vec6::Zero();             // the wrench fed to the law (dead-band applied), before Eq. (17)
  Vec6 gamma_e_C = Vec6::Zero();           // the wrench the law used: Eq. (17)'s gamma_e under manual, else gamma
  Vec6 twist_law_C = Vec6::Zero();         // the law's twist, before saturation (m/s, rad/s)
  Vec6 twist_cmd_C = Vec6::Zero();         // the commanded twist, saturated; zero on a fault
  bool saturated = false;                  // the twist limits scaled it
  std::uint32_t faults = kFaultNone;       // TickFault bits
};

class Controller {
 public:
  virtual ~Controller() = default;
  // One tick. No allocation, no exception.
  virtual TickOutput Tick(const TickInput& in) = 0;
  // Back to the state at construction.
  virtual void Reset() {}
  // The law's fixture error for a TCP against a target, Eq. (10)-(14), without
  // ticking (no state changes): what the run reports against a moving
  // target's true pose. False, *error untouched, if the law has no such error
  // (or its fixture has become degenerate).
  virtual bool Error(const Pose& /*tcp*/, const Pose& /*target*/, DeviationError* /*error*/) const { return false; }
};

}  // namespace vfsim
