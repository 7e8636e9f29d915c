// Forked processes and pipes for transport_bench: the driver forks one
// process per DDS participant (before any DDS entity exists in it) and
// talks to each over a pair of pipes. Not thread-safe.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace flatslide::bench {

using Clock = std::chrono::steady_clock;  // CLOCK_MONOTONIC: one clock for every process

void write_all(int fd, const void* data, size_t n);
// Throws when nothing arrives within timeout_s seconds or the peer died.
void read_all(int fd, void* data, size_t n, int timeout_s);
void send_i64(int fd, int64_t v);
int64_t recv_i64(int fd, int timeout_s = 300);
void send_doubles(int fd, const std::vector<double>& v);
std::vector<double> recv_doubles(int fd, int timeout_s = 300);
bool pipe_ready(int fd);

// A forked process: `to` writes to it, `from` reads from it.
struct Proc {
  pid_t pid = -1;
  int to = -1, from = -1;
};

// Forks a process that runs body(from_driver, to_driver) and exits with its
// status (1 on an exception, printed on stderr). Call before any DDS entity
// exists in this process.
Proc spawn(const std::string& name, const std::function<int(int, int)>& body);
// Waits for `p` to exit; returns its exit status (1 when killed).
int reap(Proc& p);
// SIGKILLs and reaps every child still alive (after an error).
void kill_children();

template <class F>
void wait_until(F ready, const char* what) {
  const auto end = Clock::now() + std::chrono::seconds(30);
  while (!ready()) {
    if (Clock::now() > end) throw std::runtime_error(std::string("bench: timed out waiting for ") + what);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

// The p-quantile (0..1) of v; NaN when empty.
double percentile(std::vector<double> v, double p);

}  // namespace flatslide::bench
