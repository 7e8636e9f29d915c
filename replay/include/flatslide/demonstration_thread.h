// Records expert demonstrations on a thread of its own while the replay
// service serves (the expert's look-ahead takes about half a second per
// episode, too long to block the sample replies), handing finished episodes
// over under a mutex. A source that throws ends the recording: the error is
// kept for the serving loop to report, the process is not terminated.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "flatslide/demonstrations.h"

namespace flatslide {

class DemonstrationThread {
 public:
  // Called on the thread only: `done` says the recording is complete,
  // `next` records one episode, `summary` counts what was recorded.
  struct Source {
    std::function<bool()> done;
    std::function<std::vector<Transition>()> next;
    std::function<DemonstrationSummary()> summary;
  };
  explicit DemonstrationThread(Source source);
  // Stops after the episode under way.
  ~DemonstrationThread();
  DemonstrationThread(const DemonstrationThread&) = delete;
  DemonstrationThread& operator=(const DemonstrationThread&) = delete;

  // The transitions finished since the last call.
  std::vector<Transition> take();
  // The thread has ended (complete, stopped or failed); nothing arrives after.
  bool done() const { return finished_; }
  DemonstrationSummary summary();
  // Why the recording ended early: the source's exception; empty otherwise.
  std::string error();

 private:
  void work();
  Source source_;
  std::mutex mutex_;
  std::vector<Transition> ready_;
  DemonstrationSummary summary_;
  std::string error_;
  std::atomic<bool> stop_{false}, finished_{false};
  std::thread thread_;  // last: starts after the members it uses
};

// A source recording with `recorder` (owned by the source).
DemonstrationThread::Source recorder_source(std::unique_ptr<DemonstrationRecorder> recorder);

}  // namespace flatslide
