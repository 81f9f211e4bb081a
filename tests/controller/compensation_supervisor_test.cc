// Sec. 6's threshold combination: switching and hysteresis.
#include "controller/compensation_supervisor.h"
#include "controller/parameter_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace vfsim {
namespace {

SupervisorThresholds Thresholds() {
  SupervisorThresholds t;
  t.pos_manual_m = 2e-3;
  t.pos_autonomous_m = 1e-3;
  t.ori_manual_rad = 0.02;
  t.ori_autonomous_rad = 0.01;
  return t;
}

TEST(CompensationSupervisor, StartsManualAndHandsOverOnlyBelowTheLowThreshold) {
  CompensationSupervisor s(Thresholds());
  EXPECT_EQ(s.current(), ActiveLaw::kManual);
  EXPECT_EQ(s.Update(5e-3, 0), ActiveLaw::kManual);    // far off: the user brings it in
  EXPECT_EQ(s.Update(1.5e-3, 0), ActiveLaw::kManual);  // inside the band: still manual
  EXPECT_EQ(s.Update(0.9e-3, 0.02), ActiveLaw::kManual) << "orientation still too far";
  EXPECT_EQ(s.Update(0.9e-3, 0.009), ActiveLaw::kAutonomous);
}

TEST(CompensationSupervisor, AutonomousHoldsInsideTheBandAndYieldsAboveIt) {
  CompensationSupervisor s(Thresholds());
  ASSERT_EQ(s.Update(0, 0), ActiveLaw::kAutonomous);
  EXPECT_EQ(s.Update(1.9e-3, 0.019), ActiveLaw::kAutonomous);  // inside the band
  EXPECT_EQ(s.Update(2.1e-3, 0), ActiveLaw::kManual);          // position above
  EXPECT_EQ(s.Update(1.5e-3, 0), ActiveLaw::kManual);          // back in the band: stays manual
  EXPECT_EQ(s.Update(0.5e-3, 0), ActiveLaw::kAutonomous);
  EXPECT_EQ(s.Update(0, 0.021), ActiveLaw::kManual);           // orientation above
}

// An error hovering around either threshold, with noise smaller than the band,
// switches at most once.
TEST(CompensationSupervisor, NoiseAroundAThresholdCannotChatter) {
  for (double centre : {1e-3, 2e-3}) {
    CompensationSupervisor s(Thresholds());
    ActiveLaw last = s.current();
    int switches = 0;
    for (int i = 0; i < 10000; ++i) {
      const double noise = 0.45e-3 * std::sin(0.7 * i) * std::cos(1.3 * i);
      const ActiveLaw law = s.Update(centre + noise, 0);
      switches += law != last;
      last = law;
    }
    EXPECT_LE(switches, 1) << "centre " << centre;
  }
}

TEST(CompensationSupervisor, NonFiniteErrorGoesManual) {
  CompensationSupervisor s(Thresholds());
  ASSERT_EQ(s.Update(0, 0), ActiveLaw::kAutonomous);
  EXPECT_EQ(s.Update(NAN, 0), ActiveLaw::kManual);
  EXPECT_EQ(s.Update(NAN, 0), ActiveLaw::kManual);
  s.Reset();
  EXPECT_EQ(s.current(), ActiveLaw::kManual);
}

// Inverted thresholds (it would switch on every tick between them) are a
// caller's bug; a scenario's are refused at load, with their keys
// (tests/bad_inputs: thresholds_inverted, thresholds_ori_inverted).
TEST(CompensationSupervisor, DemandsThresholdsThatDoNotInvert) {
  SupervisorThresholds t = Thresholds();
  t.pos_autonomous_m = 2 * t.pos_manual_m;
  try {
    CompensationSupervisor s(t);
    FAIL() << "accepted inverted thresholds";
  } catch (const InvariantError& e) {
    EXPECT_NE(std::string(e.what()).find("0 <= autonomous <= manual"), std::string::npos) << e.what();
  }
  t = Thresholds();
  t.ori_autonomous_rad = -0.1;
  EXPECT_THROW(CompensationSupervisor{t}, InvariantError);
  t = Thresholds();
  t.ori_manual_rad = INFINITY;
  EXPECT_THROW(CompensationSupervisor{t}, InvariantError);
  // An empty band works (without hysteresis): autonomous below, manual above.
  t = Thresholds();
  t.pos_autonomous_m = t.pos_manual_m;
  CompensationSupervisor s(t);
  EXPECT_EQ(s.Update(0.5 * t.pos_manual_m, 0), ActiveLaw::kAutonomous);
  EXPECT_EQ(s.Update(1.5 * t.pos_manual_m, 0), ActiveLaw::kManual);
}

}  // namespace
}  // namespace vfsim
