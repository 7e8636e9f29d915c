#include "flatslide/ur_link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace flatslide {

namespace {

// A connected socket to host:port within timeout_ms, or -1 with `error`.
int connect_tcp(const std::string& host, int port, int timeout_ms, std::string& error) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = getaddrinfo(host.c_str(), service.c_str(), &hints, &found); rc != 0) {
    error = gai_strerror(rc);
    return -1;
  }
  const int fd = socket(found->ai_family, found->ai_socktype, found->ai_protocol);
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  int rc = connect(fd, found->ai_addr, found->ai_addrlen);
  freeaddrinfo(found);
  if (rc != 0 && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    rc = poll(&p, 1, timeout_ms);
    int so_error = 0;
    socklen_t len = sizeof so_error;
    getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len);
    if (rc == 0) error = "no connection within " + std::to_string(timeout_ms) + " ms";
    else if (so_error != 0) error = std::strerror(so_error);
    rc = (rc > 0 && so_error == 0) ? 0 : -1;
  } else if (rc != 0) {
    error = std::strerror(errno);
  }
  if (rc != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

UrLink::UrLink(const RobotConfig& config, double connect_timeout)
    : host_(config.host), script_port_(config.script_port), state_port_(config.state_port) {
  const int ms = static_cast<int>(connect_timeout * 1000);
  std::string error;
  script_fd_ = connect_tcp(host_, script_port_, ms, error);
  if (script_fd_ < 0) throw UrLinkError(where(script_port_) + ": cannot connect: " + error);
  state_fd_ = connect_tcp(host_, state_port_, ms, error);
  if (state_fd_ < 0) {
    close(script_fd_);
    throw UrLinkError(where(state_port_) + ": cannot connect: " + error);
  }
}

UrLink::~UrLink() {
  if (script_fd_ >= 0) close(script_fd_);
  if (state_fd_ >= 0) close(state_fd_);
}

std::string UrLink::where(int port) const { return host_ + ":" + std::to_string(port); }

void UrLink::send_script(const std::string& script) {
  size_t sent = 0;
  while (sent < script.size()) {
    const ssize_t n = send(script_fd_, script.data() + sent, script.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{script_fd_, POLLOUT, 0};
      poll(&p, 1, 100);
      continue;
    }
    if (n <= 0) throw UrLinkError(where(script_port_) + ": sending the script failed: " +
                                  std::strerror(errno));
    sent += static_cast<size_t>(n);
  }
}

std::optional<UrState> UrLink::next_state(double timeout) {
  pollfd p{state_fd_, POLLIN, 0};
  const int ms = static_cast<int>(timeout * 1000);
  while (pending_.size() < kRealtimePacketSize) {
    if (poll(&p, 1, ms) == 0) return std::nullopt;
    uint8_t buf[kRealtimePacketSize];
    const ssize_t n = recv(state_fd_, buf, kRealtimePacketSize - pending_.size(), 0);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    if (n <= 0) throw UrLinkError(where(state_port_) + ": the state stream closed");
    pending_.insert(pending_.end(), buf, buf + n);
  }
  std::string error;
  std::optional<UrState> s = decode_realtime(pending_.data(), pending_.size(), &error);
  pending_.clear();
  if (!s) throw UrLinkError(where(state_port_) + ": " + error);
  return s;
}

}  // namespace flatslide
