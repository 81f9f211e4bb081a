// The controller interface: what any virtual-fixture law sees at a 200 Hz tick
// and what it returns. The paper's laws (AdmittanceController) implement it,
// and so can a user's (examples/custom_law/); the closed loop in sim/ only
// knows this interface. A law may keep state between ticks (Sec. 6's
// supervisor does); Tick must not allocate or throw: a fault is a bit in the
// output, with a zero commanded twist.
//
// A law only commands; the simulator measures. The loop computes every error
// it reports (ticks.csv, summary.json, the fixture bound) from the TCP, the
// target and the scenario's fixture, whatever the law returns; an error the
// law reports is compared with it (law_error_mismatch in the summary). And
// one safety net holds under every law: the loop limits the twist to the
// scenario's limits (the law's compensation_C first), the joint speeds to
// the arm's, and stops the run on a non-finite twist as the law's fault.
#pragma once

#include <cstdint>

#include "controller/compensation_supervisor.h"
#include "controller/enum_names.h"
#include "controller/deviation_error.h"
#include "controller/spatial.h"

namespace vfsim {

// How deviation error is handled (Sec. 4.1-4.2, 6).
enum class CompensationMode {
  kNone,        // Eq. (6): guidance only
  kManual,      // Eq. (15)-(17), Bettini et al.
  kAutonomous,  // Eq. (18)
  kCombined,    // Sec. 6: manual above a threshold, autonomous below
};
VFSIM_ENUM_NAMES(CompensationMode, kCompensationModeNames,
    {CompensationMode::kNone, "none"}, {CompensationMode::kManual, "manual"},
    {CompensationMode::kAutonomous, "autonomous"}, {CompensationMode::kCombined, "combined"})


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
  // The law's own Eq. (10)-(14), (19), if it reports one (NotReported if it
  // does not): checked against the loop's measurement, never used for it.
  DeviationError error = DeviationError::NotReported();
  Vec6 gamma_C = Vec6::Zero();             // the wrench fed to the law (dead-band applied), before Eq. (17)
  Vec6 gamma_e_C = Vec6::Zero();           // the wrench the law used: Eq. (17)'s gamma_e under manual, else gamma
  Vec6 twist_law_C = Vec6::Zero();         // the law's twist, before saturation (m/s, rad/s)
  Vec6 twist_cmd_C = Vec6::Zero();         // the commanded twist, saturated; zero on a fault
  // The part of twist_cmd_C that has priority under the limits (Eq. 18's
  // k_V e_V): the loop's safety net keeps it first when it limits a twist.
  Vec6 compensation_C = Vec6::Zero();
  bool saturated = false;                  // the twist limits scaled it
  std::uint32_t faults = kFaultNone;       // TickFault bits
};

class Controller {
 public:
  virtual ~Controller() = default;
  // One tick. No allocation, no exception (the loop stops a law that throws
  // and records it as the law's fault).
  virtual TickOutput Tick(const TickInput& in) = 0;
  // Back to the state at construction.
  virtual void Reset() {}
  // A law with the paper's modes runs `mode` from its next tick on (the live
  // window's keys, and their replay); the same mode again changes nothing.
  // False: this law has no such modes (the call changes nothing).
  virtual bool SetMode(CompensationMode /*mode*/) { return false; }
};

}  // namespace vfsim
