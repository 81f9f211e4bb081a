// Records a hand's input as input.csv (tools/scenario/input_csv.h) while it
// drives a run: wraps the input, passes its wrench on, and writes what acted
// on the handle at each physics step (the loop reports it after its caps).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "sim/closed_loop.h"

namespace vfsim {

class InputLog final : public HandInput {
 public:
  // `source` (not owned) gives the wrench; `dt`: the model's time step. An
  // empty path records nothing (the wrapper only passes the input on).
  // `mode`: the law's mode at the start (the scenario's).
  InputLog(HandInput* source, const std::string& csv_path, double dt, CompensationMode mode);
  ~InputLog() override;
  InputLog(const InputLog&) = delete;
  InputLog& operator=(const InputLog&) = delete;

  Vec6 Wrench(long step, double t_run, const Transform& T_grip_B, const Vec6& twist_grip_B) override {
    return source_->Wrench(step, t_run, T_grip_B, twist_grip_B);
  }
  std::optional<CompensationMode> RequestedMode(long step) override {
    const std::optional<CompensationMode> m = source_->RequestedMode(step);
    if (m) mode_ = *m;
    return m;
  }
  void Applied(long step, const Vec6& wrench_B) override;
  long rows() const { return rows_; }
  // Flushes and closes; OutputError naming the file if any of it failed.
  void Close();

 private:
  HandInput* source_;
  std::string path_;
  double dt_;
  CompensationMode mode_;
  std::FILE* file_ = nullptr;
  long rows_ = 0;
  bool failed_ = false;
  std::vector<char> line_;
};

}  // namespace vfsim
