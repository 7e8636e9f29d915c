// The paper's method ("ours", section 4.2): a weight-sharing policy
// pi(s, o^k) -> (d, theta) and twin Q-networks Q(s, o^k, x^k), trained with
// TD3 on the parameterized action (k, d, theta).
//
// Actions. The policy emits a = (a_d, a_theta) in (-1, 1)^2 per object:
// d = d_min + (a_d + 1) / 2 (d_max - d_min), theta = pi a_theta (table frame).
// The critics see the action as (a_d, cos theta, sin theta), continuous
// across theta = +-pi, optionally with the slide's displacement and the slid
// object's edge margins after it (critic_input.h).
// Choice of object: k* = argmax_k Q1(s, o^k, pi(s, o^k)) over the slidable
//   objects (on the table, in reach).
// Target (eq. 3, 6), TD3 details:
//   a'_k = clip(pi'(s', o^k') + clip(N(0, target_noise), +-noise_clip), +-1)
//   y    = r + discount * max_k' min_i Q'_i(s', o^k', a'_k')
//   with discount = gamma^n (0 when the episode ended by success, fall or
//   instability; a step-limit end still bootstraps), the max over s'
//   slidable objects (none: y = r).
// Critic loss: sum_i mean (Q_i(s, o^k, x^k) - y)^2 at the executed object k.
// Actor loss (eq. 5): -mean Q1(s, o^k, pi(s, o^k)) over EVERY slidable object
//   of s, not only the executed one: each object's proposed slide gets a
//   gradient from each sampled state (our choice: more signal per sample,
//   and every object's action matters because argmax may pick any of them).
// Q-filtered behaviour cloning (ours, beyond the paper; bc_weight 0 = the
//   paper's loss): the actor loss adds
//   bc_weight * (1/B) sum_b [Q1(s_b, o^k, a_b) > Q1(s_b, o^k, pi(s_b, o^k))]
//     * ((a_d - a_d,b)^2 + |e^{i pi a_theta} - e^{i pi a_theta,b}|^2)
//   at each sample's executed object k, a_b its stored action (demonstration
//   or earlier exploration): the policy moves toward a stored action only
//   where the critic rates it above the policy's own (Nair et al. 2018's
//   Q-filter, applied to every sample, since a sample need not say which
//   buffer it came from). Q1 at the stored action is the critic step's own
//   forward (before that step's critic update), Q1 at pi the actor step's
//   (after it): one update apart. Why: the r3 runs without it settled on 1 cm
//   slides (docs/learning.md); the gradient of Q alone did not find the
//   demonstrations' long slides. Its own effect is not measured apart (the
//   r3 gain came mostly from more demonstrations; docs/learning.md).
// Delayed actor and target updates every policy_delay critic updates;
// targets follow by Polyak averaging (tau). Gradients clipped by global norm.
#pragma once

#include <functional>
#include <random>
#include <vector>

#include "flatslide/critic_input.h"
#include "flatslide/large_margin.h"
#include "flatslide/nn/optim.h"
#include "flatslide/set_net.h"
#include "flatslide/sim_config.h"
#include "flatslide/simulator.h"

namespace flatslide {

// A minibatch in network form: object columns of every s and s'.
struct AgentBatch {
  nn::Mat<float> x;               // object_dim x (objects of all s)
  std::vector<int> offsets;       // size B + 1, state b owns [offsets[b], offsets[b+1])
  nn::Mat<float> x_next;          // object_dim x (objects of all s')
  std::vector<int> offsets_next;  // size B + 1
  std::vector<int> executed;      // B: column in x of the slid object
  nn::Mat<float> action;          // 2 x B: executed (a_d, a_theta)
  std::vector<float> reward;      // B
  std::vector<float> discount;    // B: gamma^n, 0 when terminal
  int demo_rows = 0;              // the first demo_rows states are demonstrations (B_d)
  int size() const { return static_cast<int>(reward.size()); }
};

struct PerObjectTd3Config {
  // The actor's head is linear; the agent squashes it, a = tanh(u), and adds
  // preact_penalty * mean(u^2) to the actor loss so u stays where tanh has a
  // gradient (a saturated tanh froze d at d_min in early runs).
  // LayerNorm on by default: the one-object runs of docs/learning.md learned
  // to 94% with it, and without it stalled below 50%.
  // The max over the other objects in the heads' context (set_net.h) is
  // off: with it on, a full run learned more slowly than two without it
  // (lower greedy success with one target, more falls; docs/learning.md).
  SetNetSpec actor{{128, 128}, {128}, /*tanh_output=*/false, /*layer_norm=*/true,
                   /*context_max=*/false};
  double preact_penalty = 1e-2;
  double bc_weight = 1.0;        // Q-filtered behaviour cloning (above); 0 = off
  // Demonstration rows (AgentBatch::demo_rows) are cloned without the Q
  // filter (ours; false = every row filtered). Why: the filter trusts a
  // critic whose error is as large as the differences it filters on; cloned
  // unfiltered, the imitation ceiling rose at nine objects (docs/learning.md).
  bool bc_demo_unfiltered = true;
  SetNetSpec critic{{128, 128}, {128}, /*tanh_output=*/false, /*layer_norm=*/true,
                    /*context_max=*/false};
  double actor_lr = 3e-4;
  double critic_lr = 3e-4;
  double tau = 0.005;            // Polyak factor of the target networks
  int policy_delay = 2;          // critic updates per actor update
  // Smaller than TD3's 0.1 / 0.3: the success window in d is a few cm
  // (0.1 of a_d is 7 mm); 0.03 / 0.1 learned r3 faster (docs/learning.md).
  double target_noise = 0.03;    // std of the target policy smoothing, action units
  double target_noise_clip = 0.1;
  double grad_clip = 10.0;       // global gradient norm
  uint64_t seed = 1;             // weight initialisation
  // Act-time search (ours, beyond the paper; both empty = off, the paper's
  // act): around each slidable object's proposal a, the grid
  // a + (s_d, s_theta) for s_d in {0, +-search_d...}, s_theta in
  // {0, +-search_theta...} (action units; a_d clamped, a_theta wrapped) is
  // scored by min(Q1, Q2), and the best candidate replaces the proposal; k*
  // is then the argmax of that score. Why: the Q-filter of behaviour cloning
  // finds the critic preferring a stored action to the policy's on 16-45% of
  // a batch, so the actor lags its critic; the twin minimum keeps the search
  // from picking one critic's spike. Costs one critic head pass per
  // candidate (the encoders run once). Deterministic (no random draws).
  // Off by default: it raised r3 on every set of weights tried, r6 only on
  // some (more falls on others; docs/learning.md).
  std::vector<double> search_d;
  std::vector<double> search_theta;
  // The critics also see the slide's displacement and the slid object's
  // edge margins after it (critic_input.h); off = the paper's (a_d, theta).
  bool critic_displacement = false;
  // Act-time vetoes (ours, beyond the paper; 0 / false = the paper's choice
  // of k over every slidable object): k* leaves out an object whose
  // proposed slide the primitive would cut below veto_drag_m (m, its planned
  // drag, slide_plan.h: a guard stops it at once), and with
  // veto_graspable a target already graspable. When every slidable object
  // is vetoed, the choice is over all of them. Why: in the step-limit
  // episodes at nine objects (tools/step_tally) most steps made no progress,
  // a fifth were drags under 3 mm and a seventh slid a graspable target.
  // 5 mm by default: it raised r9 and c6 on every set of weights tried;
  // veto_graspable off: it did not (docs/learning.md).
  double veto_drag_m = 0.005;
  bool veto_graspable = false;
  // Act-time look-ahead (ours, beyond the paper; 0 = off; act_lookahead.h):
  // the greedy choice's `lookahead` best objects by Q1 (after the vetoes)
  // are each slid once in a twin simulator started from the env's state,
  // which the robot bridge builds from perceived poses and the catalogue's
  // shapes and physics. Without lookahead_value the first whose result
  // drops nothing, stays stable and moves the slid object is taken (a
  // veto, Q still orders the objects); with it, the one of highest
  // r + lookahead_discount * max_k Q1(s', pi(s', o^k)) (0 after an end).
  // Greedy acting only (act_lookahead.h). Why: the critic ranks slides it
  // cannot see through; at nine objects the step-limit episodes were mostly
  // slides that made no progress. By value alone 3 did best (more
  // candidates, more of the critic's errors to pick), the veto alone turned
  // falls into step limits; 9 (every object at nine) with lookahead_actions
  // below (docs/learning.md).
  int lookahead = 9;
  bool lookahead_value = true;
  // Slides deep the by-value look-ahead searches: 1 scores each candidate by
  // r + discount * V(s'); d > 1 scores it by r + discount * the best of the
  // greedy choice's `lookahead` candidates at s', searched d - 1 deep
  // (lookahead^d slides per act at most; a simulated success stops a level).
  int lookahead_depth = 1;
  // By value, the last level's V(s') becomes the discounted return of this
  // many greedy (vetoed) steps in the twin from s' plus the discounted V of
  // where they end (0 = V(s') alone). Every score stops at the episode's
  // step limit: a state with no step left is worth 0. 5: at nine objects
  // it turned most step-limit episodes into successes (3 did worse on c9,
  // depth 2 worse than both; docs/learning.md), for about 4 times the
  // one-slide look-ahead's time per act.
  int lookahead_rollout = 5;
  double lookahead_discount = 0.95;  // per step; train settings set it to replay.gamma
  // On: each candidate scored in estimated actions instead of by the
  // critic: 1 for its slide plus the least j + h(s_j) over the first
  // lookahead_rollout greedy (vetoed) steps s_1..s_j from where it ends (j = 0:
  // that state), h the scripted expert's cost-to-go (expert_cost_to_go: poses,
  // shapes and the task only); the fewest actions win, a slide that drops
  // something or goes unstable never does (lookahead_value and
  // lookahead_depth are not read then: one level, by these scores).
  bool lookahead_actions = true;
  // actions, with lookahead_actions: every candidate within this many
  // estimated actions of the fewest competes by value instead (the
  // by-value score of lookahead_value, from the same rollout); 0 = the
  // fewest estimated actions alone. 0.25, with the expert's act a candidate:
  // fewer actions on r9, c6 and c9 than 0.5 and 1 (within 0.01 elsewhere),
  // and fewer step limits than 0, whose step-limit episodes slid the same
  // obstacles back and forth (docs/learning.md).
  double lookahead_actions_slack = 0.25;
  // On: the scripted expert's act at the state (flatslide/expert.h: poses,
  // shapes and the task, its own one-step simulation) joins the candidates,
  // scored as they are. On: on two seeds' weights fewer actions on all six
  // suites and no fewer successes, for a quarter more time per act
  // (docs/learning.md); tools/step_tally counts how often it wins.
  bool lookahead_expert = true;
  // Action units, with lookahead_actions (both empty = off): once the
  // candidates are scored, the chosen one's (a_d, a_theta) moved by every
  // pair of {0, +-lookahead_refine_d...} x {0, +-lookahead_refine_theta...}
  // but (0, 0) (a_d clamped, a_theta wrapped) is scored as the candidates
  // are and competes with them. Why: the look-ahead picks the object, but
  // each object's slide is the policy's single proposal, whose distance or
  // direction may fall just short of what the rollout rewards. 0.15 (about
  // 1 cm of d) and 0.05, 0.1 (9, 18 degrees): fewer actions at nine objects
  // on both seeds' weights than without, than theta 0.05 alone, and than d
  // 0.15 and 0.3 alone, for fourteen more rollouts per act (docs/learning.md).
  std::vector<double> lookahead_refine_d{0.15};
  std::vector<double> lookahead_refine_theta{0.05, 0.1};
  // With the refinements: while the last round's winner is a refinement,
  // its own untried refinements join, for at most this many rounds (1: the
  // chosen candidate's alone), a local search at the rollout's cost per
  // round. 3 with lookahead_refine_top 2: fewer or as many actions on all
  // six suites on both seeds' weights, c9 6.57 -> 6.47 on their mean;
  // three rounds alone bought c9 0.02 (docs/learning.md).
  int lookahead_refine_rounds = 3;
  // With the refinements: the first round refines the chosen candidate and
  // the next this many - 1 of fewest estimated actions (1: the chosen alone).
  // 2: with three rounds, as above.
  int lookahead_refine_top = 2;
  // In actions: a candidate's rollout stops once its score can change no
  // pick (under the best's by more than the slack and under the
  // lookahead_refine_top-th best so far; its later steps cost at least
  // their index). Exact: the same choice as without, in fewer twin slides;
  // off only to measure what it saves (deploy/bench.sh learner).
  bool lookahead_cut = true;
  // Large-margin loss on the choice of object for demonstration rows (ours
  // beyond the paper, after DQfD; large_margin.h): each critic's loss adds
  // margin_weight * mean over the batch's demonstration rows of
  // max(0, max_{k != k_E} Q(s, o^k, pi(s, o^k)) + margin - Q(s, o^{k_E}, a_E)).
  // 0 = off. Why: the TD loss never compares the objects of one state, and
  // the critic alone chooses k (no loss elsewhere says which object the
  // expert slid); trained on the demonstrations alone, the agent reached
  // r9 65% and c9 35% with it against 20% and 0% without (docs/learning.md).
  double margin_weight = 1.0;
  double margin = 0.5;           // Q units (a step costs -1)
};

// Whether acting should leave out object k with the proposal (a_d, a_theta)
// (PerObjectTd3Config::veto_drag_m); empty = no veto.
using ActVeto = std::function<bool(int object, float a_d, float a_theta)>;

// Exploration (Algorithm 1 line 25 decays both).
struct Exploration {
  double epsilon = 0.0;  // probability of a uniformly random slidable object
  double delta = 0.0;    // std of Gaussian noise on (a_d, a_theta)
};

struct ActionChoice {
  int object = -1;          // -1: nothing slidable
  float a_d = 0, a_theta = 0;
  std::vector<float> q;     // Q1 of every object's proposal (NaN: not slidable or vetoed)
  std::vector<float> proposals;  // 2 n: (a_d, a_theta) of every object's proposal pi(s, o^k)
};

struct UpdateStats {
  double critic_loss = 0;
  double actor_loss = 0;    // of the last actor update
  double q_mean = 0;        // mean Q1 at the executed actions
  double target_mean = 0;
  double critic_grad_norm = 0;
  double bc_share = 0;      // share of the last actor update's samples cloned
  double margin_share = 0;  // share of the demonstration rows whose margin hinge is active (Q1)
  int skipped_steps = 0;    // optimiser steps not taken: the gradient norm was not finite
  bool actor_updated = false;
};

class PerObjectTd3Agent {
 public:
  PerObjectTd3Agent(int object_dim, const PerObjectTd3Config& config, const PrimitiveConfig& bounds);

  // x: object_dim x n columns of one state (observation.h).
  // `veto`: objects acting leaves out (ActVeto), given their proposals.
  ActionChoice act(const float* x, int n, const Exploration& explore, std::mt19937_64& rng,
                   const ActVeto& veto = {});
  UpdateStats update(const AgentBatch& batch, std::mt19937_64& rng);

  SlideAction to_slide(const ActionChoice& choice) const;
  // The (a_d, a_theta) that produce (d, theta) (inverse of to_slide).
  void encode(double distance, double angle, float& a_d, float& a_theta) const;

  int64_t updates() const { return updates_; }
  const PerObjectTd3Config& config() const { return config_; }

  // Checkpoint: every network (online and target) and optimizer state into
  // `dir` (created), plus the update count. load() throws nn::WeightsError
  // or std::runtime_error naming the file when anything does not match;
  // a failed load may leave some networks loaded (load into a fresh agent).
  void save(const std::filesystem::path& dir);
  void load(const std::filesystem::path& dir);
  SetNet& actor() { return actor_; }
  SetNet& critic(int i) { return i == 0 ? q1_ : q2_; }

 private:
  // The Q-TD3 baseline (qtd3_agent.h) reuses these networks and steps.
  friend class QTd3Agent;
  // a = tanh(u) for the actor's raw output u (2 x n).
  static nn::Mat<float> squash(const nn::CRef<float>& u);
  void target_values(const AgentBatch& b, std::mt19937_64& rng, std::vector<float>& y);
  double critic_step(const AgentBatch& b, const std::vector<float>& y, UpdateStats& stats);
  // For the margin loss: appends the other slidable objects of each
  // demonstration row to query_ and their proposals pi(s, o^k) to `actions`.
  std::vector<MarginRow> add_margin_queries(const AgentBatch& b, nn::Mat<float>& actions);
  double actor_step(const AgentBatch& b, UpdateStats& stats);
  // Adds the Q-filtered behaviour-cloning term's gradient (w.r.t. a) to
  // d_a for the executed objects; returns the term's loss.
  double clone_step(const AgentBatch& b, const nn::Mat<float>& a, const nn::CRef<float>& q,
                    nn::Mat<float>& d_a, UpdateStats& stats);
  // Act-time search (PerObjectTd3Config::search_d): replaces a's columns of the
  // `slidable` objects by their best candidate, and score[j] by its
  // min(Q1, Q2).
  void search_around(const nn::CRef<float>& x, const std::vector<int>& offsets,
                     const std::vector<int>& slidable, nn::Mat<float>& a,
                     std::vector<float>& score);

  PerObjectTd3Config config_;
  PrimitiveConfig bounds_;
  int object_dim_;
  CriticInput critic_in_;
  SetNet actor_, actor_target_, q1_, q2_, q1_target_, q2_target_;
  SetNetAdam actor_opt_, critic1_opt_, critic2_opt_;
  int64_t updates_ = 0;
  // Scratch reused across calls.
  nn::Mat<float> extra_, grad_, empty_;
  std::vector<int> query_;
  std::vector<float> q_data_;  // Q1 at the stored actions, from the last critic step
  std::vector<int> position_;  // column of x -> its place in query_, or -1
};

}  // namespace flatslide
