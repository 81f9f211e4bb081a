// The transport delay between the 200 Hz controller and the servo driver: on
// the modiCAS arm a command leaves the LabVIEW-RT loop at the end of its cycle
// and crosses the PA10's bus (nominally a 2 ms cycle) before the 1538 Hz
// velocity loop sees it. Modelled as a pure delay of whole physics steps:
// what goes in at step n comes out at step n + steps. Deterministic.
#pragma once

#include <vector>

#include "sim/robot_model.h"

namespace vfsim {

class CommandDelay {
 public:
  // steps >= 0; the line starts full of zero commands for `joints` joints
  // (the arm held still).
  CommandDelay(int steps, int joints);

  // One physics step: takes this step's command, returns the one the servo
  // acts on now (the command of `steps` steps ago; this one if steps = 0).
  VecJ Push(const VecJ& command);

  int steps() const { return static_cast<int>(line_.size()); }

 private:
  std::vector<VecJ> line_;  // a ring: line_[head_] is the oldest command
  std::size_t head_ = 0;
};

}  // namespace vfsim
