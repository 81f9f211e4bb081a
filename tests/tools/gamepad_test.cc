// The gamepad device (tools/live/gamepad.h) driven by SDL2's virtual
// joystick (SDL 2.26): the sticks, triggers and shoulders reach the wrench
// as documented, with the dead zone, and no controller is a clear refusal.
#include <gtest/gtest.h>

#include <SDL2/SDL.h>

#include <chrono>
#include <thread>

#include "tools/live/gamepad.h"
#include "tools/live/spacemouse.h"

namespace vfsim {
namespace {

TEST(Gamepad, TheMappingIsTheDocumentedOne) {
  GamepadState s;
  EXPECT_EQ(GamepadWrench(s), Vec6::Zero());
  s.left_y = -1;  // stick up
  EXPECT_NEAR(GamepadWrench(s)[0], kGamepadForceN, 1e-12);
  s = {};
  s.left_x = -1;  // stick left
  EXPECT_NEAR(GamepadWrench(s)[1], kGamepadForceN, 1e-12);
  s = {};
  s.trigger_right = 1;
  EXPECT_NEAR(GamepadWrench(s)[2], kGamepadForceN, 1e-12);
  s.trigger_left = 1;
  EXPECT_NEAR(GamepadWrench(s)[2], 0, 1e-12);
  s = {};
  s.shoulder_left = true;
  EXPECT_NEAR(GamepadWrench(s)[5], kGamepadTorqueNm, 1e-12);
  s = {};
  s.left_x = 0.05;  // inside the dead zone
  s.right_x = 0.05;
  EXPECT_EQ(GamepadWrench(s), Vec6::Zero());
  s.left_x = 0.54;  // half way through what is beyond it
  EXPECT_NEAR(GamepadWrench(s)[1], -kGamepadForceN * 0.5, 1e-12);
}

TEST(Gamepad, AVirtualControllersSticksBecomeTheWrench) {
  ASSERT_EQ(SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER), 0) << SDL_GetError();
  const int index = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_GAMECONTROLLER, SDL_CONTROLLER_AXIS_MAX,
                                              SDL_CONTROLLER_BUTTON_MAX, 0);
  ASSERT_GE(index, 0) << SDL_GetError();
  SDL_Joystick* joystick = SDL_JoystickOpen(index);
  ASSERT_NE(joystick, nullptr);
  std::string why;
  std::unique_ptr<Gamepad> pad = Gamepad::OpenFirst(&why);
  ASSERT_NE(pad, nullptr) << why;
  SDL_JoystickSetVirtualAxis(joystick, SDL_CONTROLLER_AXIS_LEFTY, -32767);       // up: +x
  SDL_JoystickSetVirtualAxis(joystick, SDL_CONTROLLER_AXIS_TRIGGERRIGHT, 32767);  // up: +z
  SDL_JoystickSetVirtualButton(joystick, SDL_CONTROLLER_BUTTON_RIGHTSHOULDER, 1);  // -z torque
  const Vec6 expected = (Vec6() << kGamepadForceN, 0, kGamepadForceN, 0, 0, -kGamepadTorqueNm).finished();
  // Wait for the state: the device's thread polls at 500 Hz (bounded, not a sleep-and-hope).
  Vec6 got = Vec6::Zero();
  for (int i = 0; i < 2000 && (got - expected).norm() > 1e-3; ++i) {
    got = pad->Latest();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_LT((got - expected).norm(), 1e-3) << got.transpose();
  pad.reset();
  SDL_JoystickClose(joystick);
  SDL_JoystickDetachVirtual(index);
  std::unique_ptr<Gamepad> none = Gamepad::OpenFirst(&why);
  EXPECT_EQ(none, nullptr);
  EXPECT_NE(why.find("no game controller found"), std::string::npos) << why;
  SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
}

// spacenavd's frame (x right, y up, z toward the user) onto the base frame
// of a user facing the arm (looking along base -x): a rotation, not a mirror.
TEST(SpaceMouse, TheMappingIsARotationOntoTheBaseFrame) {
  Mat3 M;
  for (int i = 0; i < 3; ++i) {
    int a[3] = {0, 0, 0};
    a[i] = 350;
    M.col(i) = SpaceMouseWrench(a[0], a[1], a[2], 0, 0, 0).head<3>() / kSpaceMouseForceN;
    EXPECT_EQ(SpaceMouseWrench(0, 0, 0, a[0], a[1], a[2]).tail<3>() / kSpaceMouseTorqueNm, M.col(i));
  }
  EXPECT_EQ(M.col(0), Vec3(0, 1, 0));  // right: +y
  EXPECT_EQ(M.col(1), Vec3(0, 0, 1));  // up: +z
  EXPECT_EQ(M.col(2), Vec3(1, 0, 0));  // toward the user: +x
  EXPECT_NEAR(M.determinant(), 1, 1e-15);
}

}  // namespace
}  // namespace vfsim
