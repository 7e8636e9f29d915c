#include "flatslide/rate_limiter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flatslide {

std::string validate(const RateLimiterConfig& c) {
  if (!std::isfinite(c.samples_per_insert) || c.samples_per_insert < 0) {
    return "samples_per_insert " + std::to_string(c.samples_per_insert) +
           " is not finite and >= 0";
  }
  if (c.min_size_to_sample < 1) {
    return "min_size_to_sample " + std::to_string(c.min_size_to_sample) + " is below 1";
  }
  if (c.samples_per_insert > 0 &&
      !(std::isfinite(c.tolerance) && 2 * c.tolerance >= std::max(1.0, c.samples_per_insert))) {
    return "samples_per_insert_tolerance " + std::to_string(c.tolerance) +
           " is below max(1, samples_per_insert) / 2 (one insert would overshoot the window)";
  }
  return {};
}

RateLimiter::RateLimiter(const RateLimiterConfig& config) : config_(config) {
  if (std::string e = validate(config); !e.empty()) throw std::invalid_argument(e);
}

bool RateLimiter::can_insert(int64_t n) const {
  if (size() + n <= config_.min_size_to_sample) return true;
  const double spi = config_.samples_per_insert;
  if (spi == 0) return true;
  const double diff = static_cast<double>(counters_.inserts + n) * spi -
                      static_cast<double>(counters_.samples);
  return diff <= static_cast<double>(config_.min_size_to_sample) * spi + config_.tolerance;
}

bool RateLimiter::can_sample(int64_t n) const {
  if (size() < config_.min_size_to_sample) return false;
  const double spi = config_.samples_per_insert;
  if (spi == 0) return true;
  const double diff = static_cast<double>(counters_.inserts) * spi -
                      static_cast<double>(counters_.samples + n);
  return diff >= static_cast<double>(config_.min_size_to_sample) * spi - config_.tolerance;
}

void RateLimiter::set_counters(const RateLimiterCounters& c) {
  if (c.inserts < 0 || c.deletes < 0 || c.samples < 0 || c.deletes > c.inserts) {
    throw std::invalid_argument("rate limiter counters inserts " + std::to_string(c.inserts) +
                                ", deletes " + std::to_string(c.deletes) + ", samples " +
                                std::to_string(c.samples) + " are inconsistent");
  }
  counters_ = c;
}

}  // namespace flatslide
