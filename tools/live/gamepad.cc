// The gamepad device: SDL2's game controllers.
#include "tools/live/gamepad.h"

#include <SDL2/SDL.h>

#include <chrono>
#include <cmath>

namespace vfsim {
namespace {

double DeadZone(double v) {
  const double a = std::abs(v);
  return a <= kGamepadDeadZone ? 0 : std::copysign((a - kGamepadDeadZone) / (1 - kGamepadDeadZone), v);
}

double Axis(SDL_GameController* c, SDL_GameControllerAxis a) {
  return std::max(-1.0, SDL_GameControllerGetAxis(c, a) / 32767.0);
}

}  // namespace

Vec6 GamepadWrench(const GamepadState& s) {
  Vec6 w;
  w << -DeadZone(s.left_y), -DeadZone(s.left_x), DeadZone(s.trigger_right) - DeadZone(s.trigger_left),
      DeadZone(s.right_x), -DeadZone(s.right_y), (s.shoulder_left ? 1.0 : 0.0) - (s.shoulder_right ? 1.0 : 0.0);
  w.head<3>() *= kGamepadForceN;
  w.tail<3>() *= kGamepadTorqueNm;
  return w;
}

std::unique_ptr<Gamepad> Gamepad::OpenFirst(std::string* why) {
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");  // the window need not have the focus
  if (SDL_WasInit(SDL_INIT_GAMECONTROLLER) == 0 && SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0) {
    *why = std::string("SDL cannot start its game controllers: ") + SDL_GetError();
    return nullptr;
  }
  for (int i = 0; i < SDL_NumJoysticks(); ++i)
    if (SDL_IsGameController(i))
      if (SDL_GameController* c = SDL_GameControllerOpen(i)) return std::unique_ptr<Gamepad>(new Gamepad(c));
  *why = "no game controller found (" + std::to_string(SDL_NumJoysticks()) +
         " joysticks; is it plugged in, and may this user read /dev/input?)";
  return nullptr;
}

Gamepad::Gamepad(void* controller) : controller_(controller) {
  const char* n = SDL_GameControllerName(static_cast<SDL_GameController*>(controller_));
  name_ = n ? n : "a game controller";
  thread_ = std::thread([this] { Poll(); });
}

Gamepad::~Gamepad() {
  stop_ = true;
  thread_.join();
  SDL_GameControllerClose(static_cast<SDL_GameController*>(controller_));
}

void Gamepad::Poll() {
  auto* c = static_cast<SDL_GameController*>(controller_);
  while (!stop_) {
    SDL_GameControllerUpdate();
    GamepadState s;
    s.left_x = Axis(c, SDL_CONTROLLER_AXIS_LEFTX), s.left_y = Axis(c, SDL_CONTROLLER_AXIS_LEFTY);
    s.right_x = Axis(c, SDL_CONTROLLER_AXIS_RIGHTX), s.right_y = Axis(c, SDL_CONTROLLER_AXIS_RIGHTY);
    s.trigger_left = Axis(c, SDL_CONTROLLER_AXIS_TRIGGERLEFT), s.trigger_right = Axis(c, SDL_CONTROLLER_AXIS_TRIGGERRIGHT);
    s.shoulder_left = SDL_GameControllerGetButton(c, SDL_CONTROLLER_BUTTON_LEFTSHOULDER);
    s.shoulder_right = SDL_GameControllerGetButton(c, SDL_CONTROLLER_BUTTON_RIGHTSHOULDER);
    const Vec6 w = SDL_GameControllerGetAttached(c) ? GamepadWrench(s) : Vec6::Zero();  // unplugged: nothing
    {
      std::lock_guard<std::mutex> lock(mutex_);
      latest_ = w;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

Vec6 Gamepad::Latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

}  // namespace vfsim
