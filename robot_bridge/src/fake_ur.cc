#include "flatslide/fake_ur.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <regex>

#include "flatslide/ur_state.h"

namespace flatslide {

namespace {

constexpr double kPeriod = 1.0 / 125;  // s, the CB3 stream

int listen_loopback(int& port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  listen(fd, 4);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  port = ntohs(a.sin_port);
  return fd;
}

int accept_ready(int listener) {
  pollfd p{listener, POLLIN, 0};
  return poll(&p, 1, 0) > 0 ? accept(listener, nullptr, nullptr) : -1;
}

}  // namespace

FakeUr::FakeUr(std::array<double, 3> tool) : tool_(tool), target_(tool) {
  listen_script_ = listen_loopback(script_port_);
  listen_state_ = listen_loopback(state_port_);
  thread_ = std::thread([this] { run(); });
}

FakeUr::~FakeUr() {
  done_ = true;
  thread_.join();
  close(listen_script_);
  close(listen_state_);
}

std::vector<std::string> FakeUr::programs() const {
  std::lock_guard<std::mutex> l(mu_);
  return programs_;
}

std::array<double, 3> FakeUr::tool() const {
  std::lock_guard<std::mutex> l(mu_);
  return tool_;
}

void FakeUr::read_scripts(int fd) {
  char buf[4096];
  pollfd p{fd, POLLIN, 0};
  while (poll(&p, 1, 0) > 0) {
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;  // closed: parse what came before
    std::lock_guard<std::mutex> l(mu_);
    buffer_.append(buf, static_cast<size_t>(n));
  }
  static const std::regex movel(
      R"(movel\(p\[([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+),[^\]]*\], a=[0-9.e]+, v=([0-9.e]+)\))");
  std::lock_guard<std::mutex> l(mu_);
  for (size_t end; (end = buffer_.find('\n')) != std::string::npos;) {
    const std::string line = buffer_.substr(0, end);
    buffer_.erase(0, end + 1);
    std::smatch m;
    if (line.rfind("stopl", 0) == 0) {
      ++stops_;
      target_ = tool_;
    } else if (std::regex_search(line, m, movel)) {
      target_ = {std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
      speed_ = std::stod(m[4]);
      programs_.push_back(line);
    }
  }
}

void FakeUr::step(double dt) {
  std::lock_guard<std::mutex> l(mu_);
  time_ += dt;
  if (protective_) return;  // the arm halts
  double d2 = 0;
  for (int i = 0; i < 3; ++i) d2 += (target_[i] - tool_[i]) * (target_[i] - tool_[i]);
  const double d = std::sqrt(d2), s = speed_ * speed_factor_ * dt;
  for (int i = 0; i < 3; ++i) tool_[i] = d <= s ? target_[i] : tool_[i] + (target_[i] - tool_[i]) * s / d;
  if (d > 0 && trace_.size() < kMaxTrace) trace_.push_back(tool_);
}

std::vector<std::array<double, 3>> FakeUr::take_trace() {
  std::lock_guard<std::mutex> l(mu_);
  std::vector<std::array<double, 3>> out;
  out.swap(trace_);
  return out;
}

void FakeUr::stream(int fd) {
  UrState s;
  {
    std::lock_guard<std::mutex> l(mu_);
    s.time = time_;
    s.tool_actual = {tool_[0], tool_[1], tool_[2] + offset_z_, 3.14159, 0, 0};
  }
  s.robot_mode = kUrRobotModeRunning;
  s.safety_mode = protective_ ? static_cast<int>(UrSafetyMode::kProtectiveStop)
                              : static_cast<int>(UrSafetyMode::kNormal);
  const std::vector<uint8_t> p = encode_realtime(s);
  send(fd, p.data(), p.size(), MSG_NOSIGNAL);
}

void FakeUr::run() {
  int script = -1, state = -1;
  while (!done_) {
    if (script == -1) script = accept_ready(listen_script_);
    if (state == -1) state = accept_ready(listen_state_);
    if (drop_) {
      if (script >= 0) close(script);
      if (state >= 0) close(state);
      script = state = -2;  // never accept again
    }
    if (script >= 0) read_scripts(script);
    step(kPeriod);
    if (state >= 0 && !silent_) stream(state);
    std::this_thread::sleep_for(std::chrono::duration<double>(kPeriod));
  }
  if (script >= 0) close(script);
  if (state >= 0) close(state);
}

}  // namespace flatslide
