// The SpaceMouse device: spacenavd through libspnav.
#include "tools/live/spacemouse.h"

#include <poll.h>
#include <spnav.h>

namespace vfsim {

Vec6 SpaceMouseWrench(int x, int y, int z, int rx, int ry, int rz) {
  Vec6 w;
  w << z, x, y, rz, rx, ry;
  w.head<3>() *= kSpaceMouseForceN / kSpaceMouseFullScale;
  w.tail<3>() *= kSpaceMouseTorqueNm / kSpaceMouseFullScale;
  return w;
}

std::unique_ptr<SpaceMouse> SpaceMouse::Open(std::string* why) {
  if (spnav_open() == -1) {
    *why = "spacenavd is not running (no daemon at $SPNAV_SOCKET, /etc/spnavrc's socket or /var/run/spnav.sock; "
           "start it with: spacenavd, or systemctl start spacenavd)";
    return nullptr;
  }
  return std::unique_ptr<SpaceMouse>(new SpaceMouse());
}

SpaceMouse::SpaceMouse() { thread_ = std::thread([this] { Poll(); }); }

SpaceMouse::~SpaceMouse() {
  stop_ = true;
  thread_.join();
  spnav_close();
}

void SpaceMouse::Poll() {
  while (!stop_) {
    pollfd p{spnav_fd(), POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    if (p.revents & (POLLHUP | POLLERR)) break;  // the daemon went away: Latest goes to zero
    spnav_event e;
    while (spnav_poll_event(&e) > 0) {
      if (e.type != SPNAV_EVENT_MOTION) continue;
      const Vec6 w = SpaceMouseWrench(e.motion.x, e.motion.y, e.motion.z, e.motion.rx, e.motion.ry, e.motion.rz);
      std::lock_guard<std::mutex> lock(mutex_);
      latest_ = w;
      last_report_ = std::chrono::steady_clock::now();
      ++reports_;
    }
  }
}

Vec6 SpaceMouse::Latest(std::chrono::steady_clock::time_point now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (reports_ == 0 || std::chrono::duration<double>(now - last_report_).count() > kSpaceMouseSilenceS)
    return Vec6::Zero();
  return latest_;
}

}  // namespace vfsim
