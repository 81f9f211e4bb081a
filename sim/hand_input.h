// The hand's wrench from outside the loop, in place of the scripted hand: a
// live device (`vfsim live`), or a recording replayed step by step.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "controller/controller.h"
#include "controller/spatial.h"
#include "sim/robot_model.h"

namespace vfsim {

// A recorded hand, per physics step of the run proper: the wrench at the
// grip (N, N m, base frame) and the law's mode the person had chosen.
struct RecordedInput {
  std::vector<Vec6> wrench_B;
  std::vector<CompensationMode> mode;
};

// The hand's wrench from outside the loop, in place of the scripted hand: a
// live device (`vfsim live`) or a recording. Asked on every physics step of
// the run proper, n = 0, 1, ... at t_run = n dt; the wrench (N, N m; base
// frame, at the grip) acts beyond the sensor as the scripted hand's does,
// held to LoopConfig's input caps (the steps it cut are counted).
class HandInput {
 public:
  virtual ~HandInput() = default;
  virtual Vec6 Wrench(long step, double t_run, const Transform& T_grip_B, const Vec6& twist_grip_B) = 0;
  // The law's mode the person asks for from this step on (a key; its
  // replay), passed to Controller::SetMode; nullopt: no change. Asked just
  // before Wrench, every step.
  virtual std::optional<CompensationMode> RequestedMode(long /*step*/) { return std::nullopt; }
  // What then acted on the handle at that step, after the caps (to record).
  virtual void Applied(long /*step*/, const Vec6& /*wrench_B*/) {}
};

// A recording replayed: its wrench at each step, zero after its end; its
// mode at the first step and wherever it changed.
std::unique_ptr<HandInput> ReplayedInput(std::shared_ptr<const RecordedInput> rows);

}  // namespace vfsim
