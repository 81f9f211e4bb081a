// Threshold switching between manual and autonomous compensation (Sec. 6).
#include "controller/compensation_supervisor.h"

#include "controller/parameter_check.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vfsim {

namespace {

void CheckPair(const char* low_key, double low, const char* high_key, double high) {
  if (std::isfinite(low) && std::isfinite(high) && low >= 0 && low < high) return;
  const std::string low_name = std::string("control.thresholds.") + low_key;
  throw ParameterError(low_name, "not below " + std::string(high_key),
                       std::string("finite, 0 <= ") + low_key + " < " + high_key);
}

}  // namespace

void Validate(const SupervisorThresholds& t) {
  // Named by their scenario keys (the file's units: mm, deg).
  CheckPair("pos_autonomous_mm", t.pos_autonomous_m, "pos_manual_mm", t.pos_manual_m);
  CheckPair("ori_autonomous_deg", t.ori_autonomous_rad, "ori_manual_deg", t.ori_manual_rad);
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
