// The combination proposed in Sec. 6: manual compensation while the deviation
// error is above a threshold, autonomous compensation below it, so that the
// robot only ever keeps the TCP in the fixture and never drives it there on its
// own. Two thresholds per error kind give hysteresis, so noise on an error near
// the threshold cannot make the law chatter.
#pragma once

#include "controller/enum_names.h"
#include "controller/spatial.h"
#include "controller/units.h"

namespace vfsim {

enum class ActiveLaw { kNone, kManual, kAutonomous };
VFSIM_ENUM_NAMES(ActiveLaw, kActiveLawNames,
    {ActiveLaw::kNone, "none"}, {ActiveLaw::kManual, "manual"}, {ActiveLaw::kAutonomous, "autonomous"})

struct SupervisorThresholds {
  // Manual takes over when |e_Vp| > pos_manual_m OR |e_Vr| > ori_manual_rad.
  double pos_manual_m = 2e-3;
  double ori_manual_rad = DegToRad(2);
  // Autonomous resumes only when |e_Vp| < pos_autonomous_m AND
  // |e_Vr| < ori_autonomous_rad. Each must be below its manual threshold.
  double pos_autonomous_m = 1e-3;
  double ori_autonomous_rad = DegToRad(1);
};


class CompensationSupervisor {
 public:
  explicit CompensationSupervisor(const SupervisorThresholds& thresholds);

  // Feeds one tick's Eq. (19) errors; returns the law to run this tick. Starts
  // in manual (the safe side, Sec. 6): a TCP that begins far from the fixture
  // is never pulled in autonomously.
  ActiveLaw Update(double pos_m, double ori_rad);
  ActiveLaw current() const { return law_; }
  void Reset() { law_ = ActiveLaw::kManual; }

 private:
  SupervisorThresholds thresholds_;
  ActiveLaw law_ = ActiveLaw::kManual;
};

}  // namespace vfsim
