// Threshold switching between manual and autonomous compensation (Sec. 6).
#include "controller/compensation_supervisor.h"

#include "controller/parameter_check.h"

#include <cmath>

namespace vfsim {

CompensationSupervisor::CompensationSupervisor(const SupervisorThresholds& thresholds)
    : thresholds_(thresholds) {
  // Inverted thresholds would chatter between the laws on every tick; an
  // empty band (equal) only loses the hysteresis, which the loader asks for.
  const SupervisorThresholds& t = thresholds;
  VFSIM_DEMAND(IsNonNegative(t.pos_autonomous_m) && IsNonNegative(t.ori_autonomous_rad) &&
                   std::isfinite(t.pos_manual_m) && std::isfinite(t.ori_manual_rad) &&
                   t.pos_autonomous_m <= t.pos_manual_m && t.ori_autonomous_rad <= t.ori_manual_rad,
               "thresholds finite, 0 <= autonomous <= manual");
}

ActiveLaw CompensationSupervisor::Update(double pos_m, double ori_rad) {
  const SupervisorThresholds& t = thresholds_;
  if (law_ == ActiveLaw::kAutonomous) {
    // NaN compares false, so a non-finite error hands control to the user.
    if (!(pos_m <= t.pos_manual_m && ori_rad <= t.ori_manual_rad)) law_ = ActiveLaw::kManual;
  } else if (pos_m < t.pos_autonomous_m && ori_rad < t.ori_autonomous_rad) {
    law_ = ActiveLaw::kAutonomous;
  }
  return law_;
}

}  // namespace vfsim
