#include "flatslide/demonstration_thread.h"

#include <exception>
#include <utility>

namespace flatslide {

DemonstrationThread::DemonstrationThread(Source source)
    : source_(std::move(source)), thread_([this] { work(); }) {}

DemonstrationThread::~DemonstrationThread() {
  stop_ = true;
  thread_.join();
}

std::vector<Transition> DemonstrationThread::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(ready_, {});
}

DemonstrationSummary DemonstrationThread::summary() {
  std::lock_guard<std::mutex> lock(mutex_);
  return summary_;
}

std::string DemonstrationThread::error() {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void DemonstrationThread::work() {
  try {
    while (!stop_ && !source_.done()) {
      std::vector<Transition> episode = source_.next();
      const DemonstrationSummary sum = source_.summary();
      std::lock_guard<std::mutex> lock(mutex_);
      for (Transition& t : episode) ready_.push_back(std::move(t));
      summary_ = sum;
    }
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = e.what();
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = "unknown exception";
  }
  finished_ = true;
}

DemonstrationThread::Source recorder_source(std::unique_ptr<DemonstrationRecorder> recorder) {
  std::shared_ptr<DemonstrationRecorder> r(std::move(recorder));
  return {[r] { return r->done(); }, [r] { return r->next(); }, [r] { return r->summary(); }};
}

}  // namespace flatslide
