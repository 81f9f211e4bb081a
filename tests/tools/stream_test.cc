// The stream device's format and socket (tools/live/stream.h): what is
// taken, what is dropped and counted, the dead-man switch, and that it
// listens on the loopback address only.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <thread>

#include "tools/live/stream.h"

namespace vfsim {
namespace {

TEST(StreamFormat, TakesAV1WrenchWithinTheCaps) {
  WrenchMessage m;
  ASSERT_EQ(ParseWrenchMessage("vfsim/1 wrench 7 1 -2.5 3e-1 0.1 0 -0.2\n", 20, 1.5, &m), StreamDrop::kNone);
  EXPECT_EQ(m.seq, 7u);
  EXPECT_EQ(m.wrench_B, (Vec6() << 1, -2.5, 0.3, 0.1, 0, -0.2).finished());
  EXPECT_EQ(ParseWrenchMessage("vfsim/1  wrench 8 0 0 0 0 0 0", 20, 1.5, &m), StreamDrop::kNone);  // spaces
}

TEST(StreamFormat, DropsWhatIsNotOne) {
  WrenchMessage m;
  const auto drop = [&](const std::string& s) { return ParseWrenchMessage(s, 20, 1.5, &m); };
  EXPECT_EQ(drop(""), StreamDrop::kMalformed);
  EXPECT_EQ(drop("vfsim/2 wrench 1 0 0 0 0 0 0"), StreamDrop::kMalformed);    // another version
  EXPECT_EQ(drop("vfsim/1 state 1 0 0 0 0 0 0"), StreamDrop::kMalformed);     // not a wrench
  EXPECT_EQ(drop("vfsim/1 wrench 1 0 0 0 0 0"), StreamDrop::kMalformed);      // five numbers
  EXPECT_EQ(drop("vfsim/1 wrench 1 0 0 0 0 0 0 0"), StreamDrop::kMalformed);  // seven
  EXPECT_EQ(drop("vfsim/1 wrench -1 0 0 0 0 0 0"), StreamDrop::kMalformed);   // a negative count
  EXPECT_EQ(drop("vfsim/1 wrench 99999999999999999999 0 0 0 0 0 0"), StreamDrop::kMalformed);  // beyond 64 bits
  EXPECT_EQ(drop("vfsim/1 wrench 1 nan 0 0 0 0 0"), StreamDrop::kMalformed);
  EXPECT_EQ(drop("vfsim/1 wrench 1 inf 0 0 0 0 0"), StreamDrop::kMalformed);
  EXPECT_EQ(drop("vfsim/1 wrench 1 1x 0 0 0 0 0"), StreamDrop::kMalformed);
  EXPECT_EQ(drop(std::string("vfsim/1 wrench 1 0 0 0 0 0 0\0", 30)), StreamDrop::kMalformed);  // a NUL
  EXPECT_EQ(drop("vfsim/1 wrench 1 0 0\r 0 0 0 0"), StreamDrop::kMalformed);  // a CR inside the line
  EXPECT_EQ(drop("vfsim/1 wrench 1 " + std::string(600, '0') + " 0 0 0 0 0"), StreamDrop::kOversized);
  EXPECT_EQ(drop("vfsim/1 wrench 1 0 0 20.01 0 0 0"), StreamDrop::kOutOfRange);  // beyond max_force_N
  EXPECT_EQ(drop("vfsim/1 wrench 1 0 0 0 1.2 1.2 0"), StreamDrop::kOutOfRange);  // |tau| 1.7 > 1.5
}

// What a Windows driver sends: CRLF line ends, tabs between fields.
TEST(StreamFormat, TakesCrlfEndsAndTabSeparators) {
  WrenchMessage m;
  EXPECT_EQ(ParseWrenchMessage("vfsim/1 wrench 7 0 3 0 0 0 0\r\n", 20, 1.5, &m), StreamDrop::kNone);
  EXPECT_EQ(m.seq, 7u);
  EXPECT_EQ(m.wrench_B[1], 3);
  EXPECT_EQ(ParseWrenchMessage("vfsim/1\twrench\t8\t1\t2\t3\t0\t0\t0.5\r\n", 20, 1.5, &m), StreamDrop::kNone);
  EXPECT_EQ(m.seq, 8u);
  EXPECT_EQ(m.wrench_B, (Vec6() << 1, 2, 3, 0, 0, 0.5).finished());
}

// The order of the messages: per stream. A restarted sender (another
// address) starts a new stream at any SEQ; so does the same sender after the
// dead-man timeout; a SEQ far ahead is refused, not adopted, so one wild
// datagram cannot make every later message stale.
TEST(SequenceGate, ANewSenderOrSilenceStartsAStreamAndASeqFarAheadIsRefused) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  const auto ms = [&](int n) { return t0 + std::chrono::milliseconds(n); };
  SequenceGate g;
  EXPECT_EQ(g.Check(500, "a", ms(0)), StreamDrop::kNone);
  g.Take(500, "a", ms(0));
  EXPECT_EQ(g.Check(500, "a", ms(2)), StreamDrop::kStale);
  EXPECT_EQ(g.Check(499, "a", ms(2)), StreamDrop::kStale);
  EXPECT_EQ(g.Check(501, "a", ms(2)), StreamDrop::kNone);
  EXPECT_EQ(g.Check((std::uint64_t{1} << 63) - 1, "a", ms(2)), StreamDrop::kAhead);
  EXPECT_EQ(g.Check(500 + kMaxStreamSeqAhead, "a", ms(2)), StreamDrop::kNone);
  g.Take(501, "a", ms(2));
  // The sender restarted: a new socket, counting from 1 again.
  EXPECT_EQ(g.Check(1, "b", ms(4)), StreamDrop::kNone);
  g.Take(1, "b", ms(4));
  EXPECT_EQ(g.Check(2, "b", ms(6)), StreamDrop::kNone);
  // The same sender silent past the dead-man timeout, then from 1 again.
  g.Take(2, "b", ms(6));
  EXPECT_EQ(g.Check(1, "b", ms(100)), StreamDrop::kStale);
  EXPECT_EQ(g.Check(1, "b", ms(6 + 1000 * kStreamDeadManS + 1)), StreamDrop::kNone);
  EXPECT_EQ(g.streams(), 2);
}

TEST(StreamFormat, TheStateReadsBackExactly) {
  Pose p;
  p.p_B = Vec3(0.1, -0.2, 1.0 / 3);
  p.q_B = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  const Vec6 sensed = (Vec6() << 0.1, 0.2, 0.3, 1e-9, -5, 2.0 / 3).finished();
  const std::string s = FormatStateMessage(42, 1.5, sensed, p);
  std::istringstream in(s);
  std::string magic, kind;
  unsigned long seq;
  double v[14];
  in >> magic >> kind >> seq;
  for (double& x : v) in >> x;
  EXPECT_EQ(magic + " " + kind, "vfsim/1 state");
  EXPECT_EQ(seq, 42u);
  EXPECT_EQ(v[0], 1.5);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(v[1 + i], sensed[i]);
  EXPECT_EQ(v[9], 1.0 / 3);
  EXPECT_EQ(v[10], p.q_B.w());
}

TEST(StreamAddress, LoopbackOrAUnixSocketOnly) {
  EXPECT_EQ(StreamAddress::Parse("udp:47500").ToString(), "udp:127.0.0.1:47500");
  EXPECT_EQ(StreamAddress::Parse("unix:/tmp/x.sock").path, "/tmp/x.sock");
  for (const char* bad : {"udp:0", "udp:70000", "udp:0.0.0.0:47500", "tcp:47500", "47500", "unix:", "unix:a/b"})
    EXPECT_THROW(StreamAddress::Parse(bad), std::invalid_argument) << bad;
}

// A real socket: messages sent to it are taken or counted, each taken one
// answered; silent, the input goes to zero after the dead-man time.
TEST(StreamServer, TakesCountsAnswersAndStopsWhenTheSenderFallsSilent) {
  StreamServer server(StreamAddress::Parse("unix:/tmp/vfsim_stream_test_" + std::to_string(getpid()) + ".sock"), 20, 1.5);
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM, 0);
  sockaddr_un me{};
  me.sun_family = AF_UNIX;  // autobind: an abstract address of our own, for the replies
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&me), sizeof(sa_family_t)), 0);
  sockaddr_un to{};
  to.sun_family = AF_UNIX;
  std::snprintf(to.sun_path, sizeof to.sun_path, "%s", server.address().path.c_str());
  const auto send = [&](const std::string& s) {
    ASSERT_EQ(::sendto(fd, s.data(), s.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to), static_cast<ssize_t>(s.size()));
  };
  send("vfsim/1 wrench 1 0 3 0 0 0 0");
  send("hello");
  send("vfsim/1 wrench 2 0 0 50 0 0 0");
  send("vfsim/1 wrench 1 0 9 0 0 0 0");  // older than the one taken
  send(std::string(2000, 'x'));
  // Wait for the state: every datagram counted (a bounded wait, not a sleep-and-hope).
  for (int i = 0; i < 2000; ++i) {
    const StreamServer::Counts c = server.counts();
    if (c.taken + c.malformed + c.out_of_range + c.stale + c.oversized == 5) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const StreamServer::Counts c = server.counts();
  EXPECT_EQ(c.taken, 1);
  EXPECT_EQ(c.malformed, 1);
  EXPECT_EQ(c.out_of_range, 1);
  EXPECT_EQ(c.stale, 1);
  EXPECT_EQ(c.oversized, 1);
  const auto at = server.last_taken();
  EXPECT_EQ(server.Latest(at + std::chrono::milliseconds(190)), (Vec6() << 0, 3, 0, 0, 0, 0).finished());
  EXPECT_EQ(server.Latest(at + std::chrono::milliseconds(210)), Vec6::Zero());  // the dead-man switch
  EXPECT_EQ(server.counts().dead_man, 1);
  char reply[1024];
  const ssize_t n = ::recv(fd, reply, sizeof reply, 0);
  ASSERT_GT(n, 0);
  EXPECT_EQ(std::string(reply, static_cast<std::size_t>(n)).rfind("vfsim/1 state 1 ", 0), 0u);
  ::close(fd);
}

// A sender restarted against a running session (its count from 1 again, a
// new socket) is taken at once; a wild SEQ from the running one is refused
// and the messages after it are still taken; a dropped message is answered
// with why.
TEST(StreamServer, ARestartedSenderIsTakenAndAWildSeqLocksNothingOut) {
  StreamServer server(StreamAddress::Parse("unix:/tmp/vfsim_stream_restart_" + std::to_string(getpid()) + ".sock"), 20,
                      1.5);
  sockaddr_un to{};
  to.sun_family = AF_UNIX;
  std::snprintf(to.sun_path, sizeof to.sun_path, "%s", server.address().path.c_str());
  const auto open = [] {
    const int fd = ::socket(AF_UNIX, SOCK_DGRAM, 0);
    sockaddr_un me{};
    me.sun_family = AF_UNIX;  // autobind: each socket its own abstract address
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&me), sizeof(sa_family_t)), 0);
    return fd;
  };
  // One message, then its answer (a bounded wait for the state, not a sleep).
  const auto ask = [&](int fd, const std::string& s) {
    EXPECT_EQ(::sendto(fd, s.data(), s.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(s.size()));
    pollfd p{fd, POLLIN, 0};
    EXPECT_EQ(::poll(&p, 1, 10000), 1) << "no answer to " << s;
    char reply[1024];
    const ssize_t n = ::recv(fd, reply, sizeof reply, 0);
    return n > 0 ? std::string(reply, static_cast<std::size_t>(n)) : std::string();
  };
  const int first = open();
  EXPECT_EQ(ask(first, "vfsim/1 wrench 59 0 1 0 0 0 0").rfind("vfsim/1 state 59 ", 0), 0u);
  EXPECT_EQ(ask(first, "vfsim/1 wrench 3 0 1 0 0 0 0"), "vfsim/1 dropped 3 stale\n");
  EXPECT_EQ(ask(first, "vfsim/1 wrench 9223372036854775807 0 1 0 0 0 0"),
            "vfsim/1 dropped 9223372036854775807 ahead\n");
  EXPECT_EQ(ask(first, "vfsim/1 wrench 60 0 1 0 0 0 0").rfind("vfsim/1 state 60 ", 0), 0u);
  EXPECT_EQ(ask(first, "hello"), "vfsim/1 dropped - malformed\n");
  const int restarted = open();
  EXPECT_EQ(ask(restarted, "vfsim/1 wrench 1 0 2 0 0 0 0").rfind("vfsim/1 state 1 ", 0), 0u);
  EXPECT_EQ(server.Latest(server.last_taken()), (Vec6() << 0, 2, 0, 0, 0, 0).finished());
  const StreamServer::Counts c = server.counts();
  EXPECT_EQ(c.taken, 3);
  EXPECT_EQ(c.stale, 1);
  EXPECT_EQ(c.ahead, 1);
  EXPECT_EQ(c.streams, 2);
  ::close(first);
  ::close(restarted);
}

// A unix: path that holds something other than a socket is the user's: the
// stream refuses it and leaves it alone (a stale socket it would replace).
TEST(StreamServer, NeverDeletesAFileThatIsNotASocket) {
  const std::string path = "/tmp/vfsim_stream_test_file_" + std::to_string(getpid());
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("keep me", f);
  std::fclose(f);
  EXPECT_THROW(StreamServer(StreamAddress::Parse("unix:" + path), 20, 1.5), std::runtime_error);
  f = std::fopen(path.c_str(), "r");
  ASSERT_NE(f, nullptr) << "the file was deleted";
  char buf[16] = {};
  EXPECT_EQ(std::string(std::fgets(buf, sizeof buf, f)), "keep me");
  std::fclose(f);
  std::remove(path.c_str());
}

TEST(StreamServer, ListensOnTheLoopbackAddressOnly) {
  StreamServer server(StreamAddress::Parse("udp:47613"), 20, 1.5);
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in other{};
  other.sin_family = AF_INET;
  other.sin_port = htons(47613);
  other.sin_addr.s_addr = htonl(0x7f000002);  // 127.0.0.2: free unless the server took every address
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&other), sizeof other), 0) << "the server bound all interfaces";
  ::close(fd);
}

}  // namespace
}  // namespace vfsim
