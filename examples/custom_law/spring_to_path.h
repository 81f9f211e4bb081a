// A virtual spring to the fixture: guidance along the fixture as in the
// paper's Eq. (6), plus a spring that pulls the TCP back onto it, k e_V, with
// its pull capped at a speed: far from the fixture the tool returns at a
// steady, bounded speed instead of the paper's Eq. (18), whose pull grows with
// the error. A small new law on vfsim's Controller interface.
#pragma once

#include "controller/admittance_controller.h"
#include "controller/controller.h"
#include "controller/virtual_fixture.h"

struct SpringParams {
  double stiffness_per_s = 3;   // k: the pull is k e_V (1/s)
  double max_pull_mps = 0.005;  // the pull's linear speed is capped here (m/s)
};

class SpringToPath final : public vfsim::Controller {
 public:
  // Throws vfsim::ParameterError (naming the scenario key) if the cap does
  // not fit inside the common twist limit.
  SpringToPath(const vfsim::VirtualFixture& fixture, const vfsim::ControllerConfig& config, const SpringParams& p);
  vfsim::TickOutput Tick(const vfsim::TickInput& in) override;

 private:
  vfsim::VirtualFixture fixture_;
  vfsim::ControllerConfig config_;
  SpringParams p_;
};
