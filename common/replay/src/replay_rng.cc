#include "flatslide/replay_rng.h"

#include <sstream>
#include <stdexcept>

namespace flatslide {

std::string ReplayRng::state() const {
  std::ostringstream s;
  s << engine_;
  return s.str();
}

void ReplayRng::set_state(const std::string& text) {
  std::istringstream s(text);
  std::mt19937_64 engine;
  s >> engine;
  if (s.fail()) throw std::invalid_argument("generator state text is malformed");
  engine_ = engine;
}

}  // namespace flatslide
