// Threshold switching between manual and autonomous compensation (Sec. 6).
#include "controller/compensation_supervisor.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vfsim {

const char* ToString(ActiveLaw law) {
  switch (law) {
    case ActiveLaw::kNone: return "none";
    case ActiveLaw::kManual: return "manual";
    case ActiveLaw::kAutonomous: return "autonomous";
  }
  return "?";
}

namespace {

void CheckPair(const char* low_name, double low, const char* high_name, double high) {
  if (std::isfinite(low) && std::isfinite(high) && low >= 0 && low < high) return;
  std::ostringstream os;
  os << "thresholds." << low_name << " = " << low << ", thresholds." << high_name << " = "
     << high << " (allowed: finite, 0 <= " << low_name << " < " << high_name << ")";
  throw std::invalid_argument(os.str());
}

}  // namespace

void Validate(const SupervisorThresholds& t) {
  CheckPair("pos_autonomous_m", t.pos_autonomous_m, "pos_manual_m", t.pos_manual_m);
  CheckPair("ori_autonomous_rad", t.ori_autonomous_rad, "ori_manual_rad", t.ori_manual_rad);
}

CompensationSupervisor::CompensationSupervisor(const SupervisorThresholds& thresholds)
    : thresholds_(thresholds) {
  Validate(thresholds_);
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
