// The controller-to-servo transport delay.
#include "sim/command_delay.h"

#include "controller/parameter_check.h"

#include <stdexcept>

namespace vfsim {

CommandDelay::CommandDelay(int steps, int joints) {
  VFSIM_DEMAND(steps >= 0, "a delay of >= 0 steps");
  VFSIM_DEMAND(joints >= 1 && joints <= kMaxJoints, "1 to kMaxJoints joints");
  line_.assign(static_cast<std::size_t>(steps), VecJ::Zero(joints));
}

VecJ CommandDelay::Push(const VecJ& command) {
  if (line_.empty()) return command;
  const VecJ out = line_[head_];
  line_[head_] = command;
  head_ = (head_ + 1) % line_.size();
  return out;
}

}  // namespace vfsim
