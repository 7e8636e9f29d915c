#include "flatslide/curriculum.h"

#include "flatslide/random.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace flatslide {

std::string validate(const CurriculumConfig& c) {
  if (c.min_objects < 2) return "min_objects must be at least 2 (a target and an obstacle)";
  if (c.max_objects < c.min_objects) return "max_objects must be at least min_objects";
  if (!(c.sigma_alpha > 0)) return "sigma_alpha must be positive";
  if (c.window < 1) return "window must be at least 1 episode";
  if (!(c.beta_low >= 0 && c.beta_low <= c.beta_high && c.beta_high <= 1)) {
    return "need 0 <= beta_low <= beta_high <= 1";
  }
  if (!(c.demo_alpha > 0 && c.demo_alpha <= 1)) return "demo_alpha must be in (0, 1]";
  if (!(c.demo_eps_1 >= 0 && c.demo_eps_1 <= c.demo_eps_2 && c.demo_eps_2 <= 1)) {
    return "need 0 <= demo_eps_1 <= demo_eps_2 <= 1";
  }
  if (!(c.xi > 0 && c.xi <= 1)) return "xi must be in (0, 1]";
  return "";
}

CurriculumController::CurriculumController(const CurriculumConfig& config, uint64_t seed)
    : config_(config), rng_(seed) {
  if (const std::string e = validate(config); !e.empty()) throw std::invalid_argument(e);
  state_.mu = config.min_objects;
  state_.epsilon = config.epsilon_start;
  state_.delta = config.delta_start;
}

double CurriculumController::sigma() const {
  return config_.sigma_alpha * (config_.max_objects - 1);
}

int CurriculumController::draw_objects() {
  // Rejection sampling of N(mu, sigma) on [min, max + 1); the window holds
  // at least one unit around mu, so acceptance is high for any sigma here.
  const double lo = config_.min_objects, hi = config_.max_objects + 1.0;
  for (int tries = 0; tries < 10000; ++tries) {
    const double x = state_.mu + sigma() * standard_normal(rng_);
    if (x >= lo && x < hi) return static_cast<int>(std::floor(x));
  }
  return state_.mu;  // unreachable in practice; keeps the draw in bounds
}

int CurriculumController::targets_for(int objects) const {
  const int most = std::max(1, objects - 1);
  if (config_.targets == TargetRule::kPaper) return std::clamp(state_.paper_targets, 1, most);
  return std::clamp(static_cast<int>(std::lround(objects / 3.0)), 1, most);
}

double CurriculumController::demo_probability() const {
  return std::clamp(1.0 - state_.zeta / config_.demo_alpha, config_.demo_eps_1,
                    config_.demo_eps_2);
}

EpisodePlan CurriculumController::plan_episode() {
  EpisodePlan p;
  p.objects = draw_objects();
  p.targets = targets_for(p.objects);
  const double u = uniform01(rng_);
  p.demo_start = state_.episodes < config_.demo_episodes_limit && u < demo_probability();
  return p;
}

void CurriculumController::report(int objects, bool success) {
  state_.window_objects.push_back(objects);
  state_.window_successes.push_back(success);
  ++state_.episodes;
  if (state_.mu >= config_.max_objects) {
    state_.epsilon = std::max(config_.epsilon_floor, state_.epsilon * config_.xi);
    state_.delta = std::max(config_.delta_floor, state_.delta * config_.xi);
  }
  if (static_cast<int>(state_.window_objects.size()) >= config_.window) update_mu();
}

void CurriculumController::update_mu() {
  int at_mu = 0, wins = 0;
  for (size_t i = 0; i < state_.window_objects.size(); ++i) {
    if (state_.window_objects[i] != state_.mu) continue;
    ++at_mu;
    wins += state_.window_successes[i] ? 1 : 0;
  }
  state_.window_objects.clear();
  state_.window_successes.clear();
  if (at_mu == 0) return;
  state_.zeta = double(wins) / at_mu;
  const int step = (state_.zeta > config_.beta_high ? 1 : 0) - (state_.zeta < config_.beta_low ? 1 : 0);
  const int next = std::clamp(state_.mu + step, config_.min_objects, config_.max_objects);
  if (next > state_.mu) ++state_.paper_targets;
  if (next < state_.mu) state_.paper_targets = std::max(1, state_.paper_targets - 1);
  state_.mu = next;
}

CurriculumState CurriculumController::state() const {
  CurriculumState s = state_;
  std::ostringstream os;
  os << rng_;
  s.rng = os.str();
  return s;
}

void CurriculumController::restore(const CurriculumState& s) {
  if (s.mu < config_.min_objects || s.mu > config_.max_objects || s.paper_targets < 1 ||
      s.window_objects.size() != s.window_successes.size() || s.episodes < 0 ||
      !(s.zeta >= 0 && s.zeta <= 1) || !(s.epsilon >= 0 && s.epsilon <= 1) ||
      !(s.delta >= 0 && s.delta <= 2)) {
    throw std::invalid_argument("curriculum state does not fit the config (mu " +
                                std::to_string(s.mu) + ")");
  }
  std::istringstream is(s.rng);
  std::mt19937_64 rng;
  if (!(is >> rng)) throw std::invalid_argument("curriculum state: bad generator state");
  state_ = s;
  state_.rng.clear();
  rng_ = rng;
}

void write_curriculum_state(std::ostream& out, const CurriculumState& s) {
  out << "curriculum " << s.mu << ' ' << s.paper_targets << ' ' << s.zeta << ' ' << s.epsilon
      << ' ' << s.delta << ' ' << s.episodes << ' ' << s.window_objects.size();
  for (size_t i = 0; i < s.window_objects.size(); ++i) {
    out << ' ' << s.window_objects[i] << ' ' << (s.window_successes[i] ? 1 : 0);
  }
  out << "\n" << s.rng << "\n";
}

CurriculumState read_curriculum_state(std::istream& in, const std::string& file) {
  CurriculumState s;
  std::string key;
  size_t n = 0;
  if (!(in >> key >> s.mu >> s.paper_targets >> s.zeta >> s.epsilon >> s.delta >> s.episodes >>
        n) ||
      key != "curriculum" || n > 100000) {
    throw std::runtime_error(file + ": expected the curriculum state");
  }
  for (size_t i = 0; i < n; ++i) {
    int objects = 0, success = 0;
    if (!(in >> objects >> success)) throw std::runtime_error(file + ": truncated curriculum");
    s.window_objects.push_back(objects);
    s.window_successes.push_back(success != 0);
  }
  in >> std::ws;
  std::getline(in, s.rng);
  return s;
}

}  // namespace flatslide
