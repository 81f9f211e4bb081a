// The gamepad device of `vfsim live`: an SDL2 game controller's sticks,
// triggers and shoulder buttons as the hand's wrench at the grip, base frame:
//
//   left stick      force along base x (up: +x) and y (left: +y)
//   triggers        force along base z (right: up, left: down)
//   right stick     torque about base x (right: +x) and y (up: +y)
//   shoulders       torque about base z (left: +z, right: -z)
//
// Full deflection is kGamepadForceN / kGamepadTorqueNm; a dead zone of
// kGamepadDeadZone of the travel around the rest gives nothing (a stick at
// rest is not exactly at zero). Polled on a thread of its own at 500 Hz.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "controller/spatial.h"

namespace vfsim {

inline constexpr double kGamepadForceN = 10, kGamepadTorqueNm = 0.5, kGamepadDeadZone = 0.08;

// The raw state of a controller, each axis in -1..1 (triggers 0..1).
struct GamepadState {
  double left_x = 0, left_y = 0, right_x = 0, right_y = 0, trigger_left = 0, trigger_right = 0;
  bool shoulder_left = false, shoulder_right = false;
};

// The mapping above (SDL's axes: y positive down).
Vec6 GamepadWrench(const GamepadState& s);

class Gamepad {
 public:
  // The first game controller SDL finds; nullptr and *why if there is none
  // (or SDL cannot start its joystick subsystem).
  static std::unique_ptr<Gamepad> OpenFirst(std::string* why);
  ~Gamepad();
  Gamepad(const Gamepad&) = delete;
  Gamepad& operator=(const Gamepad&) = delete;

  Vec6 Latest() const;
  const std::string& name() const { return name_; }

 private:
  explicit Gamepad(void* controller);
  void Poll();

  void* controller_;  // SDL_GameController
  std::string name_;
  mutable std::mutex mutex_;
  Vec6 latest_ = Vec6::Zero();
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace vfsim
