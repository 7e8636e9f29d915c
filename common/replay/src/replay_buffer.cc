#include "flatslide/replay_buffer.h"

#include <algorithm>
#include <cmath>

namespace flatslide {

std::string validate(const BufferOptions& o) {
  if (o.capacity_transitions < 1) return "capacity_transitions is 0";
  if (o.capacity_bytes < max_transition_bytes()) {
    return "capacity_bytes " + std::to_string(o.capacity_bytes) + " is below " +
           std::to_string(max_transition_bytes()) + " (one transition of " +
           std::to_string(kMaxObjects) + " objects)";
  }
  if (std::string e = validate(o.limiter); !e.empty()) return e;
  if (static_cast<std::size_t>(o.limiter.min_size_to_sample) > o.capacity_transitions) {
    return "min_size_to_sample " + std::to_string(o.limiter.min_size_to_sample) +
           " exceeds capacity_transitions " + std::to_string(o.capacity_transitions);
  }
  return {};
}

std::string validate(const ReplayConfig& c) {
  if (!(c.demo_fraction >= 0 && c.demo_fraction <= 1)) {
    return "demo_fraction " + std::to_string(c.demo_fraction) + " is outside [0, 1]";
  }
  if (c.n_step < 1) return "n_step " + std::to_string(c.n_step) + " is below 1";
  if (!(c.gamma >= 0 && c.gamma <= 1)) {
    return "gamma " + std::to_string(c.gamma) + " is outside [0, 1]";
  }
  if (std::string e = validate(train_buffer_options(c)); !e.empty()) return e;
  return validate(demo_buffer_options(c));
}

BufferOptions train_buffer_options(const ReplayConfig& c) {
  BufferOptions o;
  o.capacity_transitions = c.capacity_transitions;
  o.capacity_bytes = c.capacity_bytes;
  o.limiter.samples_per_insert = c.samples_per_insert;
  o.limiter.tolerance = c.samples_per_insert_tolerance;
  o.limiter.min_size_to_sample = static_cast<int64_t>(c.min_size_to_sample);
  o.seed = c.seed;
  return o;
}

BufferOptions demo_buffer_options(const ReplayConfig& c) {
  BufferOptions o = train_buffer_options(c);
  o.limiter.samples_per_insert = 0;
  o.limiter.min_size_to_sample = 1;
  o.seed = c.seed + 1;
  return o;
}

BufferOptions plain_buffer_options(std::size_t n) {
  BufferOptions o;
  o.capacity_transitions = std::max<std::size_t>(1, n);
  o.capacity_bytes = o.capacity_transitions * max_transition_bytes();
  o.limiter.samples_per_insert = 0;
  o.limiter.min_size_to_sample = 1;
  o.limiter.tolerance = 1;
  return o;
}

namespace {
const BufferOptions& checked(const BufferOptions& o) {
  if (std::string e = validate(o); !e.empty()) throw std::invalid_argument(e);
  return o;
}
}  // namespace

ReplayBuffer::ReplayBuffer(const BufferOptions& options, std::unique_ptr<Selector> selector)
    : options_(checked(options)),
      selector_(std::move(selector)),
      limiter_(options.limiter),
      rng_(options.seed) {
  if (!selector_) throw std::invalid_argument("ReplayBuffer: selector is null");
}

bool ReplayBuffer::can_sample(int64_t n) const {
  return !items_.empty() && limiter_.can_sample(n);
}

void ReplayBuffer::insert(Transition t) {
  if (std::string e = validate(t); !e.empty()) {
    throw std::invalid_argument("ReplayBuffer::insert: " + e);
  }
  if (!can_insert(1)) throw std::logic_error("ReplayBuffer::insert: the rate limiter blocks inserts");
  bytes_ += approx_bytes(t);
  items_.push_back(std::move(t));
  limiter_.on_insert(1);
  evict_over_caps();
}

void ReplayBuffer::evict_over_caps() {
  while (items_.size() > 1 &&
         (items_.size() > options_.capacity_transitions || bytes_ > options_.capacity_bytes)) {
    bytes_ -= approx_bytes(items_.front());
    items_.pop_front();
    limiter_.on_delete(1);
  }
}

void ReplayBuffer::sample(std::size_t n, std::vector<Transition>& out, std::size_t offset) {
  if (!can_sample(static_cast<int64_t>(n))) {
    throw std::logic_error("ReplayBuffer::sample: " + std::to_string(n) +
                           " samples not allowed now (size " + std::to_string(size()) + ")");
  }
  out.resize(offset + n);
  for (std::size_t i = 0; i < n; ++i) out[offset + i] = items_[selector_->select(size(), rng_)];
  limiter_.on_sample(static_cast<int64_t>(n));
}

BufferStats ReplayBuffer::stats() const {
  const RateLimiterCounters& c = limiter_.counters();
  return {items_.size(), bytes_, c.inserts, c.samples, c.deletes};
}

}  // namespace flatslide
