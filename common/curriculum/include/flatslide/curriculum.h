// The curriculum of Algorithm 1 (adaptive policy scaling, paper section
// 4.4): how many objects and targets the next episode has, whether it starts
// from a demonstration state, and the exploration schedule. Pure logic: no
// simulation, no transport. Owned by the learner; its state travels to the
// actors and into checkpoints.
//
// Our reading of the parts the paper leaves open:
// - Object count: n_i = floor(x), x ~ N(mu, sigma) truncated to
//   [min_objects, max_objects + 1), so n_i is in [min_objects, max_objects];
//   sigma = sigma_alpha * (max_objects - 1) (Algorithm 1 line 3).
// - Targets: the pseudo-code's T <- T +- 1 with mu would reach 8 targets of
//   9 objects, against the evaluation's one third; by default
//   targets = clamp(round(n_i / 3), 1, n_i - 1), as in the suites
//   (TargetRule::kThird). TargetRule::kPaper keeps the literal rule: T
//   starts at 1 and moves +1 / -1 when mu moves up / down (not when it stays,
//   which the pseudo-code's "else" would also count), capped to [1, n_i - 1].
// - zeta, "the success rate with mu objects": over the episodes of the last
//   window of `window` (m) episodes whose object count was round(mu); when
//   the window has none, mu stays.
// - mu' = mu + 1(zeta > beta_high) - 1(zeta < beta_low), kept in
//   [min_objects, max_objects], every `window` episodes.
// - Demo-state starts: p_d = clip(1 - zeta / demo_alpha, eps_1, eps_2), with
//   zeta the latest window's success rate (0 before the first window);
//   "n_i < M_0" of line 7 we read as "episode index < M_0" (the text says
//   M_0 is much less than M, the number of episodes): demo starts happen
//   only in the first demo_episodes_limit episodes.
// - Exploration: once mu reaches max_objects, delta and epsilon are multiplied
//   by xi after every episode (line 24-25), never below their floors.
// Not thread-safe.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace flatslide {

enum class TargetRule { kThird, kPaper };

struct CurriculumConfig {
  int min_objects = 2;          // mu starts here (1 target, 1 obstacle)
  int max_objects = 9;          // n
  double sigma_alpha = 0.1;     // sigma = sigma_alpha * (n - 1), objects
  int window = 50;              // m, episodes between updates of mu
  double beta_high = 0.8;       // mu + 1 above this success rate
  double beta_low = 0.4;        // mu - 1 below it
  TargetRule targets = TargetRule::kThird;
  double demo_alpha = 0.8;      // p_d = clip(1 - zeta / demo_alpha, eps_1, eps_2)
  double demo_eps_1 = 0.05;     // p_d floor
  double demo_eps_2 = 0.5;      // p_d ceiling
  int64_t demo_episodes_limit = 20000;  // M_0: no demo starts after this many episodes
  double epsilon_start = 0.1;   // probability of a random object
  double delta_start = 0.1;     // std of the action noise, action units
  double xi = 0.999;            // decay per episode once mu = max_objects
  double epsilon_floor = 0.02;
  double delta_floor = 0.05;
};

// Empty when valid, else a sentence naming the bad field.
std::string validate(const CurriculumConfig& config);

struct EpisodePlan {
  int objects = 2;
  int targets = 1;
  bool demo_start = false;  // start from a state on a demonstration trajectory
};

// Everything needed to continue exactly: for checkpoints and for the
// curriculum-state message to actors.
struct CurriculumState {
  int mu = 2;                    // current mean object count (an integer in Algorithm 1)
  int paper_targets = 1;         // T of TargetRule::kPaper
  double zeta = 0;               // last window's success rate at mu objects
  double epsilon = 0.1, delta = 0.1;
  int64_t episodes = 0;          // episodes reported
  std::vector<int> window_objects;     // this window's episodes so far
  std::vector<bool> window_successes;
  std::string rng;               // std::mt19937_64 state, text
};

// The state as text lines for checkpoints ("curriculum mu T zeta epsilon
// delta episodes n (objects success)*n" and the generator on a line of its
// own), and back; read throws std::runtime_error naming `file`.
void write_curriculum_state(std::ostream& out, const CurriculumState& state);
CurriculumState read_curriculum_state(std::istream& in, const std::string& file);

class CurriculumController {
 public:
  // Throws std::invalid_argument with validate()'s sentence.
  CurriculumController(const CurriculumConfig& config, uint64_t seed);

  // The next episode's object count, targets and start.
  EpisodePlan plan_episode();
  // The outcome of an episode that had `objects` objects.
  void report(int objects, bool success);

  int mu() const { return state_.mu; }
  double sigma() const;
  double zeta() const { return state_.zeta; }
  double demo_probability() const;
  double epsilon() const { return state_.epsilon; }
  double delta() const { return state_.delta; }
  int targets_for(int objects) const;

  CurriculumState state() const;
  // Throws std::invalid_argument when the state is inconsistent with the config.
  void restore(const CurriculumState& state);

  // The truncated-normal draw n_i (exposed for tests).
  int draw_objects();

 private:
  void update_mu();

  CurriculumConfig config_;
  CurriculumState state_;
  std::mt19937_64 rng_;
};

}  // namespace flatslide
