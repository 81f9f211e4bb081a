// The controller-to-servo transport delay.
#include "sim/command_delay.h"

#include "controller/parameter_check.h"

#include <stdexcept>

namespace vfsim {

CommandDelay::CommandDelay(int steps) {
  VFSIM_DEMAND(steps >= 0, "a delay of >= 0 steps");
  line_.assign(static_cast<std::size_t>(steps), Vec6j::Zero());
}

Vec6j CommandDelay::Push(const Vec6j& command) {
  if (line_.empty()) return command;
  const Vec6j out = line_[head_];
  line_[head_] = command;
  head_ = (head_ + 1) % line_.size();
  return out;
}

}  // namespace vfsim
