// A recording as the hand's input.
#include "sim/hand_input.h"

#include <cstddef>
#include <utility>

namespace vfsim {

namespace {

class Replayed final : public HandInput {
 public:
  explicit Replayed(std::shared_ptr<const RecordedInput> rows) : rows_(std::move(rows)) {}
  Vec6 Wrench(long step, double, const Transform&, const Vec6&) override {
    return In(step) ? rows_->wrench_B[static_cast<std::size_t>(step)] : Vec6::Zero();
  }
  // The same mode again changes nothing, so step 0 repeats the live run's start.
  std::optional<CompensationMode> RequestedMode(long step) override {
    if (!In(step)) return std::nullopt;
    const auto& m = rows_->mode;
    const std::size_t n = static_cast<std::size_t>(step);
    if (n == 0 || m[n] != m[n - 1]) return m[n];
    return std::nullopt;
  }

 private:
  bool In(long step) const { return step >= 0 && static_cast<std::size_t>(step) < rows_->wrench_B.size(); }
  std::shared_ptr<const RecordedInput> rows_;
};

}  // namespace

std::unique_ptr<HandInput> ReplayedInput(std::shared_ptr<const RecordedInput> rows) {
  return std::make_unique<Replayed>(std::move(rows));
}

}  // namespace vfsim
