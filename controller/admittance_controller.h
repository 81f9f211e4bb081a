// One 200 Hz tick of the virtual-fixture admittance controller (Fig. 3's outer
// loop): rotate the fixture into the control frame, measure the deviation
// error, run the configured law, check and saturate the commanded twist.
// The simulator feeds it poses and the sensed wrench; it knows nothing else.
#pragma once

#include <cstdint>

#include "controller/admittance_laws.h"
#include "controller/compensation_supervisor.h"
#include "controller/controller.h"
#include "controller/deviation_error.h"
#include "controller/spatial.h"
#include "controller/virtual_fixture.h"

namespace vfsim {

// Safety limits on the commanded twist. The hand's part of the twist is scaled
// by one factor so that neither the linear nor the angular part exceeds its
// limit: its direction is kept, and with it the instantaneous preferred
// direction (D_e couples both parts); autonomous compensation's k_V e_V is
// kept whole (SaturateTwist with priority).
struct TwistLimits {
  double linear_mps = 0.1;     // |p_dot| limit (m/s)
  double angular_radps = 0.5;  // |omega| limit (rad/s)
};

// Returns the twist scaled into the limits; *saturated says whether it was.
Vec6 SaturateTwist(const Vec6& twist, const TwistLimits& limits, bool* saturated);

// The same with priority for the compensation: `compensation` (Eq. 18's
// k_V e_V) is kept, scaled into the limits only if it alone exceeds them.
// `hand` (the admittance's part) may use what the compensation leaves of each
// limit, L (1 - claim) with claim = max over the blocks of |compensation| / L,
// and is scaled by one factor only if it exceeds that: within it Eq. 18 holds
// exactly. So the fixture holds however hard the user pushes, and the further
// off it the tool is, the less of the hand's motion a limit lets pass. The
// hand's part keeps its direction, as D_e needs. *saturated: anything was
// scaled.
Vec6 SaturateTwist(const Vec6& hand, const Vec6& compensation, const TwistLimits& limits, bool* saturated);

// The safety net under any law (sim/closed_loop.cc): a twist within the
// limits (to rounding, 1e-9 of a limit) passes unchanged, so a law that
// limits itself, as the paper's does, is not touched; one beyond them is
// limited as SaturateTwist limits the paper's, its `compensation` part (the
// law's compensation_C) first. *limited: the net changed it.
Vec6 SafetyNet(const Vec6& twist, const Vec6& compensation, const TwistLimits& limits, bool* limited);

// Manual compensation as one 6-D D_e (Eq. 15 as written) or per block (what
// the paper's results show; see ManualCompensationPerBlock).
enum class ManualCoupling { kCoupled, kPerBlock };
VFSIM_ENUM_NAMES(ManualCoupling, kManualCouplingNames,
    {ManualCoupling::kCoupled, "coupled"}, {ManualCoupling::kPerBlock, "per_block"})

// How Eq. (16)'s P_Ue is formed from D_e: as written, or banded
// (ManualCompensation).
VFSIM_ENUM_NAMES(ManualProjection, kManualProjectionNames,
    {ManualProjection::kExact, "exact"}, {ManualProjection::kBanded, "banded"})

// The units of e_V inside Eq. (15): SI (m, rad), or what a controller working
// in millimetres (and degrees) would feed it. Only the error term's weight in
// D_e changes: 1000 x for mm, 180/pi x for degrees.
enum class ManualErrorUnits { kSi, kMmRad, kMmDeg };
VFSIM_ENUM_NAMES(ManualErrorUnits, kManualErrorUnitsNames,
    {ManualErrorUnits::kSi, "si"}, {ManualErrorUnits::kMmRad, "mm_rad"}, {ManualErrorUnits::kMmDeg, "mm_deg"})

struct ControllerConfig {
  CompensationMode mode = CompensationMode::kNone;
  AdmittanceGains gains;            // Eq. (6)-(7)
  double k_d = 0.9;                 // Eq. (15), in [0, 1]
  ManualCoupling manual_coupling = ManualCoupling::kCoupled;
  ManualErrorUnits manual_error_units = ManualErrorUnits::kSi;
  ManualProjection manual_projection = ManualProjection::kExact;
  double k_V_per_s = 5.0;           // Eq. (18), >= 0 (1/s)
  // On the wrench before every law, and in Eq. (17)'s test (Deadband). The
  // Mini45's noise is one count, 1/8 N and 1/376 N m: 1 N is eight counts,
  // 0.05 N m nineteen, far above its noise peaks (controller/README.md).
  Deadband deadband{1.0, 0.05};
  SupervisorThresholds thresholds;  // kCombined only
  TwistLimits limits;
};

// What the laws can work with: gains, k_V and dead-bands finite and >= 0,
// 0 <= k_d <= 1, limits > 0. The scenario's bounds are narrower (the schema's).
bool Usable(const ControllerConfig& config);

// The fixture at a tick, for any law: Eq. (3)-(4)'s projections rotated into
// C and the deviation error, Eq. (10)-(14). False when units in different
// frames have become dependent (then *error is untouched).
bool EvaluateFixture(const VirtualFixture& fixture, const Pose& tcp, const Pose& target, ProjectionPair* P,
                     DeviationError* error);

// The paper's laws (Eq. 6, 16, 18 and Sec. 6's combination), chosen by mode.
class AdmittanceController final : public Controller {
 public:
  // InvariantError unless Usable(config).
  AdmittanceController(VirtualFixture fixture, const ControllerConfig& config);

  // One controller tick. Does not allocate and does not throw: a fault becomes
  // a flag in the output, with a zero commanded twist.
  TickOutput Tick(const TickInput& in) override;

  // Back to the state at construction (the supervisor's law).
  void Reset() override { supervisor_.Reset(); }
  // Another mode from the next tick; into `combined` its supervisor starts
  // from its law at construction, as a run in that mode does.
  bool SetMode(CompensationMode mode) override {
    if (mode != config_.mode) {
      config_.mode = mode;
      supervisor_.Reset();
    }
    return true;
  }

  const VirtualFixture& fixture() const { return fixture_; }
  const ControllerConfig& config() const { return config_; }

 private:
  VirtualFixture fixture_;
  ControllerConfig config_;
  CompensationSupervisor supervisor_;
};

}  // namespace vfsim
