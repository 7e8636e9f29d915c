#include "transport_bench_proc.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>

namespace flatslide::bench {

void write_all(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error("bench: pipe write failed (peer died?)");
    p += w;
    n -= static_cast<size_t>(w);
  }
}
void read_all(int fd, void* data, size_t n, int timeout_s) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    pollfd pf{fd, POLLIN, 0};
    const int r = ::poll(&pf, 1, timeout_s * 1000);
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) throw std::runtime_error("bench: no message from the peer within " + std::to_string(timeout_s) + " s");
    const ssize_t got = ::read(fd, p, n);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) throw std::runtime_error("bench: pipe read failed (peer died?)");
    p += got;
    n -= static_cast<size_t>(got);
  }
}
void send_i64(int fd, int64_t v) { write_all(fd, &v, sizeof v); }
int64_t recv_i64(int fd, int timeout_s) {
  int64_t v = 0;
  read_all(fd, &v, sizeof v, timeout_s);
  return v;
}
void send_doubles(int fd, const std::vector<double>& v) {
  send_i64(fd, static_cast<int64_t>(v.size()));
  if (!v.empty()) write_all(fd, v.data(), v.size() * sizeof(double));
}
std::vector<double> recv_doubles(int fd, int timeout_s) {
  const int64_t n = recv_i64(fd, timeout_s);
  if (n < 0 || n > (1 << 24)) throw std::runtime_error("bench: bad message length");
  std::vector<double> v(static_cast<size_t>(n));
  if (n > 0) read_all(fd, v.data(), v.size() * sizeof(double), timeout_s);
  return v;
}
bool pipe_ready(int fd) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0;
}


namespace {
std::vector<int> g_driver_fds;  // the driver's ends of every pipe, closed in each new child
std::vector<pid_t> g_children;  // alive, for cleanup after an error
}  // namespace

// Forks a process that runs body(from_driver, to_driver) and exits with its
// status (1 on an exception, printed on stderr). Call before any DDS entity
// exists in this process.
Proc spawn(const std::string& name, const std::function<int(int, int)>& body) {
  int down[2], up[2];
  if (pipe(down) != 0 || pipe(up) != 0) throw std::runtime_error("bench: pipe failed");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bench: fork failed");
  if (pid == 0) {
    for (int fd : g_driver_fds) ::close(fd);
    ::close(down[1]);
    ::close(up[0]);
    int rc = 1;
    try {
      rc = body(down[0], up[1]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench %s: %s\n", name.c_str(), e.what());
    }
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(rc);
  }
  ::close(down[0]);
  ::close(up[1]);
  g_driver_fds.push_back(down[1]);
  g_driver_fds.push_back(up[0]);
  g_children.push_back(pid);
  return {pid, down[1], up[0]};
}

// Waits for `p` to exit; returns its exit status (1 when killed).
int reap(Proc& p) {
  int status = 0;
  waitpid(p.pid, &status, 0);
  g_children.erase(std::remove(g_children.begin(), g_children.end(), p.pid), g_children.end());
  for (int fd : {p.to, p.from}) {
    ::close(fd);
    g_driver_fds.erase(std::remove(g_driver_fds.begin(), g_driver_fds.end(), fd), g_driver_fds.end());
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

void kill_children() {
  for (pid_t pid : g_children) {
    ::kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  g_children.clear();
}


double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace flatslide::bench
