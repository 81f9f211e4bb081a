// The stream device: its message format and its loopback socket.
#include "tools/live/stream.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "controller/number_format.h"

namespace vfsim {
namespace {

bool Separator(char c) { return c == ' ' || c == '\t'; }

// The next token of s from *pos, separated by spaces or tabs.
std::string_view Token(std::string_view s, std::size_t* pos) {
  while (*pos < s.size() && Separator(s[*pos])) ++*pos;
  const std::size_t start = *pos;
  while (*pos < s.size() && !Separator(s[*pos])) ++*pos;
  return s.substr(start, *pos - start);
}

bool Number(std::string_view t, double* v) {
  if (t.empty() || t.size() > 40) return false;
  char buf[48];
  std::memcpy(buf, t.data(), t.size());
  buf[t.size()] = '\0';
  char* end = nullptr;
  *v = std::strtod(buf, &end);
  return end == buf + t.size() && std::isfinite(*v);
}

}  // namespace

const char* StreamDropName(StreamDrop d) {
  switch (d) {
    case StreamDrop::kNone: return "none";
    case StreamDrop::kOversized: return "oversized";
    case StreamDrop::kMalformed: return "malformed";
    case StreamDrop::kOutOfRange: return "out_of_range";
    case StreamDrop::kStale: return "stale";
    case StreamDrop::kAhead: return "ahead";
  }
  return "?";
}

bool SequenceGate::Live(std::chrono::steady_clock::time_point now) const {
  return have_ && std::chrono::duration<double>(now - last_taken_).count() <= kStreamDeadManS;
}

bool SequenceGate::NewStream(const std::string& source, std::chrono::steady_clock::time_point now) const {
  return !Live(now) || source != source_;
}

StreamDrop SequenceGate::Check(std::uint64_t seq, const std::string& source,
                               std::chrono::steady_clock::time_point now) const {
  if (NewStream(source, now)) return StreamDrop::kNone;
  if (seq <= last_) return StreamDrop::kStale;
  if (seq - last_ > kMaxStreamSeqAhead) return StreamDrop::kAhead;
  return StreamDrop::kNone;
}

void SequenceGate::Take(std::uint64_t seq, const std::string& source, std::chrono::steady_clock::time_point now) {
  streams_ += NewStream(source, now);
  have_ = true;
  last_ = seq;
  source_ = source;
  last_taken_ = now;
}

StreamDrop ParseWrenchMessage(std::string_view d, double max_force_N, double max_torque_Nm, WrenchMessage* out) {
  if (d.size() > kMaxStreamMessage) return StreamDrop::kOversized;
  if (!d.empty() && d.back() == '\n') d.remove_suffix(1);
  if (!d.empty() && d.back() == '\r') d.remove_suffix(1);  // a CRLF line
  for (char c : d)
    if ((c < ' ' && c != '\t') || c > '~') return StreamDrop::kMalformed;  // printable ASCII and tabs only
  std::size_t pos = 0;
  if (Token(d, &pos) != "vfsim/1" || Token(d, &pos) != "wrench") return StreamDrop::kMalformed;
  const std::string_view seq = Token(d, &pos);
  WrenchMessage m;
  const auto [end, ec] = std::from_chars(seq.data(), seq.data() + seq.size(), m.seq);
  if (seq.empty() || ec != std::errc() || end != seq.data() + seq.size()) return StreamDrop::kMalformed;
  for (int i = 0; i < 6; ++i)
    if (!Number(Token(d, &pos), &m.wrench_B[i])) return StreamDrop::kMalformed;
  if (!Token(d, &pos).empty()) return StreamDrop::kMalformed;
  if (!(m.wrench_B.head<3>().norm() <= max_force_N) || !(m.wrench_B.tail<3>().norm() <= max_torque_Nm))
    return StreamDrop::kOutOfRange;
  *out = m;
  return StreamDrop::kNone;
}

std::string FormatStateMessage(std::uint64_t seq, double t_s, const Vec6& sensed, const Pose& tcp_B) {
  std::string s = "vfsim/1 state " + std::to_string(seq);
  char buf[32];
  const auto put = [&](double v) { s += ' ', s.append(buf, RoundTripTo(buf, buf + sizeof buf, v)); };
  put(t_s);
  for (int i = 0; i < 6; ++i) put(sensed[i]);
  for (int i = 0; i < 3; ++i) put(tcp_B.p_B[i]);
  for (double c : {tcp_B.q_B.w(), tcp_B.q_B.x(), tcp_B.q_B.y(), tcp_B.q_B.z()}) put(c);
  return s + "\n";
}

StreamAddress StreamAddress::Parse(const std::string& text) {
  const std::string allowed =
      "udp:PORT (listens on 127.0.0.1 only) or unix:NAME (a datagram socket in $XDG_RUNTIME_DIR) or unix:/PATH";
  StreamAddress a;
  if (text.rfind("udp:", 0) == 0) {
    const std::string p = text.substr(4);
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), a.port);
    if (p.empty() || ec != std::errc() || end != p.data() + p.size() || a.port < 1 || a.port > 65535)
      throw std::invalid_argument("'" + text + "': not a port 1..65535 (allowed: " + allowed + ")");
    return a;
  }
  if (text.rfind("unix:", 0) == 0 && text.size() > 5) {
    a.unix_socket = true;
    a.path = text.substr(5);
    if (a.path.front() != '/') {
      const char* run = std::getenv("XDG_RUNTIME_DIR");
      if (!run || !*run)
        throw std::invalid_argument("'" + text + "': XDG_RUNTIME_DIR is not set (allowed: unix:/PATH, or set it)");
      if (a.path.find('/') != std::string::npos)
        throw std::invalid_argument("'" + text + "': a bare name (allowed: " + allowed + ")");
      a.path = std::string(run) + "/" + a.path;
    }
    if (a.path.size() >= sizeof(sockaddr_un{}.sun_path))
      throw std::invalid_argument("'" + text + "': the path is too long for a socket (allowed: under 108 bytes)");
    return a;
  }
  throw std::invalid_argument("'" + text + "' (allowed: " + allowed + ")");
}

std::string StreamAddress::ToString() const {
  return unix_socket ? "unix:" + path : "udp:127.0.0.1:" + std::to_string(port);
}

StreamServer::StreamServer(const StreamAddress& address, double max_force_N, double max_torque_Nm)
    : address_(address), max_force_N_(max_force_N), max_torque_Nm_(max_torque_Nm) {
  const auto fail = [&](const std::string& what) {
    const std::string why = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    throw std::runtime_error("the stream cannot " + what + " " + address_.ToString() + ": " + why);
  };
  if (address_.unix_socket) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) fail("open");
    // A stale socket of an earlier session goes; anything else at the path
    // is the user's, and stays (bind then fails, naming it).
    struct stat st {};
    if (::lstat(address_.path.c_str(), &st) == 0 && S_ISSOCK(st.st_mode)) ::unlink(address_.path.c_str());
    sockaddr_un sa{};
    sa.sun_family = AF_UNIX;
    std::memcpy(sa.sun_path, address_.path.c_str(), address_.path.size() + 1);
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) fail("listen on");
  } else {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) fail("open");
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(static_cast<std::uint16_t>(address_.port));
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // never all interfaces
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) fail("listen on");
  }
  thread_ = std::thread([this] { Listen(); });
}

StreamServer::~StreamServer() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  ::close(fd_);
  if (address_.unix_socket) ::unlink(address_.path.c_str());
}

void StreamServer::Listen() {
  std::vector<char> buf(kMaxStreamMessage + 2);
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    sockaddr_storage from{};
    socklen_t from_len = sizeof from;
    // MSG_TRUNC: the datagram's real length, to refuse an oversized one.
    const ssize_t n = ::recvfrom(fd_, buf.data(), buf.size(), MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) continue;
    const std::size_t size = static_cast<std::size_t>(n);
    WrenchMessage m;
    m.seq = 0;
    StreamDrop drop = size > buf.size() ? StreamDrop::kOversized
                                         : ParseWrenchMessage(std::string_view(buf.data(), size), max_force_N_,
                                                              max_torque_Nm_, &m);
    const bool seq_read = drop == StreamDrop::kNone;  // a dropped message's SEQ is echoed only if it was read
    // The sender's address: a restarted sender (a new socket) is a new stream.
    const std::string source(reinterpret_cast<const char*>(&from), std::min<std::size_t>(from_len, sizeof from));
    std::string reply;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto now = std::chrono::steady_clock::now();
      if (drop == StreamDrop::kNone) drop = gate_.Check(m.seq, source, now);
      switch (drop) {
        case StreamDrop::kOversized: ++counts_.oversized; break;
        case StreamDrop::kMalformed: ++counts_.malformed; break;
        case StreamDrop::kOutOfRange: ++counts_.out_of_range; break;
        case StreamDrop::kStale: ++counts_.stale; break;
        case StreamDrop::kAhead: ++counts_.ahead; break;
        case StreamDrop::kNone:
          ++counts_.taken;
          gate_.Take(m.seq, source, now);
          counts_.streams = gate_.streams();
          latest_ = m.wrench_B;
          reply = FormatStateMessage(m.seq, state_t_, state_sensed_, state_tcp_);
          break;
      }
      // A message dropped is answered too, saying why: a sender can tell a
      // deaf vfsim from one that refuses what it sends.
      if (drop != StreamDrop::kNone)
        reply = std::string("vfsim/1 dropped ") + (seq_read ? std::to_string(m.seq) : std::string("-")) + " " +
                StreamDropName(drop) + "\n";
    }
    if (!reply.empty() && from_len > 0)
      ::sendto(fd_, reply.data(), reply.size(), MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), from_len);
  }
}

Vec6 StreamServer::Latest(std::chrono::steady_clock::time_point now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const bool live = gate_.Live(now);
  if (!live && !dead_ && gate_.any()) ++counts_.dead_man;  // each time the sender fell silent
  dead_ = !live;
  return live ? latest_ : Vec6::Zero();
}

void StreamServer::Publish(double t_s, const Vec6& sensed, const Pose& tcp_B) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_t_ = t_s, state_sensed_ = sensed, state_tcp_ = tcp_B;
}

std::chrono::steady_clock::time_point StreamServer::last_taken() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return gate_.last_taken();
}

StreamServer::Counts StreamServer::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

}  // namespace vfsim
