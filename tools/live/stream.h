// The stream device of `vfsim live`: any program (a haptic device's driver,
// a script) sends the hand's wrench as datagrams on a local socket and gets
// the sensed wrench and the TCP pose back. Version 1, ASCII, one message per
// datagram, fields separated by spaces or tabs, at most kMaxStreamMessage
// bytes, ended by nothing, "\n" or "\r\n":
//
//   to vfsim:   vfsim/1 wrench SEQ FX FY FZ TX TY TZ
//   from vfsim: vfsim/1 state SEQ T FX FY FZ TX TY TZ PX PY PZ QW QX QY QZ
//          or:  vfsim/1 dropped SEQ REASON   (REASON: StreamDropName; SEQ "-" if unread)
//
// SEQ: the sender's message count (a whole number, increasing; vfsim
// echoes the last it took). The order is kept per stream (SequenceGate): a
// message no newer than the last taken is stale, one more than
// kMaxStreamSeqAhead ahead of it is refused (not adopted), and a new stream
// starts, taking any SEQ, when a message comes from another address (a
// restarted sender) or after the dead-man timeout. The wrench: N and N m at the grip, base frame.
// The state: run time T (s), the sensed wrench (the F/T sensor, tool frame
// at the TCP, as the controller reads it) and the TCP's position (m) and
// orientation (a unit quaternion), base frame. A message that is too long,
// malformed, out of the scenario's effort caps or older than the last taken
// is dropped and counted, never applied. A sender that goes silent for
// kStreamDeadManS brings the hand's input to zero (a dead-man switch).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

#include "controller/spatial.h"

namespace vfsim {

inline constexpr std::size_t kMaxStreamMessage = 512;
inline constexpr double kStreamDeadManS = 0.2;

inline constexpr std::uint64_t kMaxStreamSeqAhead = 10000;  // 20 s of messages at 500 per second

enum class StreamDrop { kNone, kOversized, kMalformed, kOutOfRange, kStale, kAhead };
// "oversized", "malformed", "out_of_range", "stale", "ahead" (the reply's REASON).
const char* StreamDropName(StreamDrop d);

// The order of the messages taken: which SEQ it takes from which sender.
class SequenceGate {
 public:
  // kNone (taken) or kStale / kAhead. `source`: the sender's address bytes.
  StreamDrop Check(std::uint64_t seq, const std::string& source, std::chrono::steady_clock::time_point now) const;
  void Take(std::uint64_t seq, const std::string& source, std::chrono::steady_clock::time_point now);
  long streams() const { return streams_; }  // streams started (the first, a new sender, after silence)
  // A message taken within kStreamDeadManS of `now` (the dead-man switch's test too).
  bool Live(std::chrono::steady_clock::time_point now) const;
  bool any() const { return have_; }  // a message taken yet
  std::chrono::steady_clock::time_point last_taken() const { return last_taken_; }

 private:
  bool NewStream(const std::string& source, std::chrono::steady_clock::time_point now) const;
  bool have_ = false;
  std::uint64_t last_ = 0;
  std::string source_;
  std::chrono::steady_clock::time_point last_taken_{};
  long streams_ = 0;
};

struct WrenchMessage {
  std::uint64_t seq = 0;
  Vec6 wrench_B = Vec6::Zero();
};

// Parses one datagram; kNone and *out filled if it is a v1 wrench message
// within the caps (|f| <= max_force_N, |tau| <= max_torque_Nm).
StreamDrop ParseWrenchMessage(std::string_view datagram, double max_force_N, double max_torque_Nm,
                              WrenchMessage* out);
// The reply: "vfsim/1 state ..." with every number as the shortest text
// that reads back the same.
std::string FormatStateMessage(std::uint64_t seq, double t_s, const Vec6& sensed, const Pose& tcp_B);

// Where the stream listens: "udp:PORT" (127.0.0.1 only) or "unix:PATH" (a
// datagram socket; a bare name goes in $XDG_RUNTIME_DIR). Throws
// std::invalid_argument naming the allowed forms; never all interfaces.
struct StreamAddress {
  bool unix_socket = false;
  int port = 0;
  std::string path;
  static StreamAddress Parse(const std::string& text);
  std::string ToString() const;
};

// Listens on a thread; the latest wrench taken and the counts of what was
// dropped. Replies to each message taken with the state last published.
class StreamServer {
 public:
  StreamServer(const StreamAddress& address, double max_force_N, double max_torque_Nm);
  ~StreamServer();
  StreamServer(const StreamServer&) = delete;
  StreamServer& operator=(const StreamServer&) = delete;

  // The wrench to apply now: the latest taken, or zero if none came within
  // kStreamDeadManS (or none yet).
  Vec6 Latest(std::chrono::steady_clock::time_point now) const;
  void Publish(double t_s, const Vec6& sensed, const Pose& tcp_B);

  struct Counts {
    long taken = 0, oversized = 0, malformed = 0, out_of_range = 0, stale = 0, ahead = 0, dead_man = 0;
    long streams = 0;  // streams started: the first sender, a restarted one, one after silence
  };
  Counts counts() const;
  // When the latest message was taken (the dead-man switch counts from it).
  std::chrono::steady_clock::time_point last_taken() const;
  const StreamAddress& address() const { return address_; }

 private:
  void Listen();

  StreamAddress address_;
  double max_force_N_, max_torque_Nm_;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  Vec6 latest_ = Vec6::Zero();
  SequenceGate gate_;  // also when the latest was taken (the dead-man switch)
  mutable bool dead_ = true;
  mutable Counts counts_;
  double state_t_ = 0;
  Vec6 state_sensed_ = Vec6::Zero();
  Pose state_tcp_;
  std::thread thread_;
};

}  // namespace vfsim
