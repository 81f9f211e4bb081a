// The SpaceMouse device of `vfsim live`: a 3Dconnexion-style 6-D mouse
// through spacenavd (libspnav), its displacement as the hand's wrench at the
// grip, base frame. spacenavd reports x right, y up, z toward the user (a
// right-handed frame); for a user in front of the arm, looking along base
// -x, those are base +y, +z and +x (a rotation):
//
//   force_B  = kSpaceMouseForceN  / kSpaceMouseFullScale * (z, x, y)
//   torque_B = kSpaceMouseTorqueNm / kSpaceMouseFullScale * (rz, rx, ry)
//
// kSpaceMouseFullScale is spacenavd's default full deflection. The device
// keeps reporting while it is held off centre and reports zeros when let go;
// no report for kSpaceMouseSilenceS (unplugged, the daemon gone) is zero.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "controller/spatial.h"

namespace vfsim {

inline constexpr double kSpaceMouseForceN = 10, kSpaceMouseTorqueNm = 0.5, kSpaceMouseFullScale = 350;
inline constexpr double kSpaceMouseSilenceS = 0.5;

// The mapping above, for spacenavd's six axes.
Vec6 SpaceMouseWrench(int x, int y, int z, int rx, int ry, int rz);

class SpaceMouse {
 public:
  // Connects to spacenavd ($SPNAV_SOCKET, /etc/spnavrc's socket, or
  // /var/run/spnav.sock); nullptr and *why if it is not running.
  static std::unique_ptr<SpaceMouse> Open(std::string* why);
  ~SpaceMouse();
  SpaceMouse(const SpaceMouse&) = delete;
  SpaceMouse& operator=(const SpaceMouse&) = delete;

  Vec6 Latest(std::chrono::steady_clock::time_point now) const;
  long reports() const { return reports_; }

 private:
  SpaceMouse();
  void Poll();

  mutable std::mutex mutex_;
  Vec6 latest_ = Vec6::Zero();
  std::chrono::steady_clock::time_point last_report_{};
  std::atomic<long> reports_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace vfsim
