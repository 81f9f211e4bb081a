// vfsim live's physics side: what the paced loop's thread and the window
// share, the device's wrench held to the wall clock (PacedDevice), and the
// run as the window sees it (WindowSink).
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "sim/closed_loop.h"
#include "sim/render/run_renderer.h"
#include "tools/live/gamepad.h"
#include "tools/live/spacemouse.h"
#include "tools/live/stream.h"

namespace vfsim::live {

using Clock = std::chrono::steady_clock;

// The mouse's spring from the grip to the point the cursor drags (MuJoCo's
// perturbation, mjv_movePerturb), and its damper; with Shift, a torsion
// spring to the dragged orientation. Ours: firm enough to move the arm
// against the admittance with a short drag, soft enough not to jerk it.
constexpr double kMouseStiffness_N_per_m = 150, kMouseDamping_Ns_per_m = 8;
constexpr double kMouseStiffness_Nm_per_rad = 2, kMouseDamping_Nms_per_rad = 0.1;
constexpr double kFrameS = 1.0 / 30;     // the window's frame period
constexpr double kChartS = 10;           // the strip chart's span

// What the physics thread and the window share.
struct Shared {
  std::mutex mutex;
  std::vector<double> qpos;
  TickRecord last;
  bool have_tick = false;
  std::vector<Vec3> trace;
  std::vector<std::pair<double, double>> chart_error, chart_force;  // (t, mm), (t, N)
  bool dragging = false, twisting = false;
  Vec3 drag_p = Vec3::Zero();
  Quat drag_q = Quat::Identity();
  double t_run = 0, wall_s = 0;
  std::atomic<bool> paused{false}, stop{false}, done{false};
  std::atomic<bool> restart{false};  // Backspace: this run ends, a new one starts from the start
  std::atomic<bool> toggle_record{false}, recording{false};  // R: recording stops, or starts (a new take)
  std::atomic<int> mode_key{-1};     // a CompensationMode asked for by a key, until the loop takes it
  std::string note;                  // a line for the overlay (what a key did)
  std::atomic<long> missed{0}, ticks{0};
};

// The device's wrench on each physics step, the step held back until its
// time on the wall clock (paced: the physics keeps real time, the window's
// frames drop if it cannot).
class PacedDevice final : public HandInput {
 public:
  // The loop's rates, whole Hz: tick k runs on the first step n with
  // n ticks_per_s >= k steps_per_s (ClosedLoop::Run).
  PacedDevice(Shared* shared, StreamServer* stream, Gamepad* gamepad, SpaceMouse* spacemouse, long steps_per_s,
              long ticks_per_s)
      : shared_(shared), stream_(stream), gamepad_(gamepad), spacemouse_(spacemouse), steps_per_s_(steps_per_s),
        ticks_per_s_(ticks_per_s) {}

  std::optional<CompensationMode> RequestedMode(long) override {
    const int m = shared_->mode_key.exchange(-1);
    if (m < 0) return std::nullopt;
    return static_cast<CompensationMode>(m);
  }

  Vec6 Wrench(long step, double t, const Transform& T_grip, const Vec6& twist) override {
    if (step == 0) start_ = Clock::now();
    while (shared_->paused && !shared_->stop) {  // the run's clock stands still
      const auto before = Clock::now();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      start_ += Clock::now() - before;
    }
    const auto due = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t));
    std::this_thread::sleep_until(due);
    const auto now = Clock::now();
    // A 200 Hz deadline missed: a tick's step began more than a tick period late.
    const bool tick_step = step == 0 || (step * ticks_per_s_) / steps_per_s_ != ((step - 1) * ticks_per_s_) / steps_per_s_;
    if (tick_step && now - due > std::chrono::duration<double>(1.0 / ticks_per_s_)) ++shared_->missed;
    if (stream_) return stream_->Latest(now);
    if (gamepad_) return gamepad_->Latest();
    if (spacemouse_) return spacemouse_->Latest(now);
    std::lock_guard<std::mutex> lock(shared_->mutex);
    Vec6 w = Vec6::Zero();
    if (shared_->dragging)
      w.head<3>() = kMouseStiffness_N_per_m * (shared_->drag_p - T_grip.p) - kMouseDamping_Ns_per_m * twist.head<3>();
    if (shared_->twisting)
      w.tail<3>() = kMouseStiffness_Nm_per_rad * RotationVector(shared_->drag_q * Quat(T_grip.R).conjugate()) -
                    kMouseDamping_Nms_per_rad * twist.tail<3>();
    return w;
  }

 private:
  Shared* shared_;
  StreamServer* stream_;
  Gamepad* gamepad_;
  SpaceMouse* spacemouse_;
  long steps_per_s_, ticks_per_s_;
  Clock::time_point start_{};
};

// The run as the window sees it.
class WindowSink final : public TickSink {
 public:
  WindowSink(Shared* shared, StreamServer* stream, const RobotModel& robot)
      : shared_(shared), stream_(stream), robot_(robot) {}
  void OnTick(const TickRecord& r) override {
    ++shared_->ticks;
    if (stream_) stream_->Publish(r.t_s, r.control.gamma_C, r.tcp_B);
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->last = r;
    shared_->have_tick = true;
    shared_->t_run = r.t_s;
    if (r.tick == 0) start_ = Clock::now();
    shared_->wall_s = std::chrono::duration<double>(Clock::now() - start_).count();
    if (shared_->trace.empty() || (shared_->trace.back() - r.tcp_B.p_B).norm() > 2e-3) shared_->trace.push_back(r.tcp_B.p_B);
    if (shared_->trace.size() > SceneDecor::kMaxTracePoints) shared_->trace.erase(shared_->trace.begin());
    auto add = [&](std::vector<std::pair<double, double>>* c, double v) {
      c->emplace_back(r.t_s, v);
      while (!c->empty() && c->front().first < r.t_s - kChartS) c->erase(c->begin());
    };
    add(&shared_->chart_error, r.error.pos_m * 1e3);
    add(&shared_->chart_force, r.hand_wrench_B.head<3>().norm());
  }
  void OnState(double, const mjData* d) override {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->qpos = robot_.Positions(d);
  }

 private:
  Shared* shared_;
  StreamServer* stream_;
  const RobotModel& robot_;
  Clock::time_point start_{};
};

}  // namespace vfsim::live
