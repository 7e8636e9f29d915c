# flatslide training settings: the learner side of a run (the world - physics,
# task, reward, scenes - is in default.yaml). Every key is optional: an absent
# key keeps the value shown here. Reference: docs/learning.md.

trainer:                         # the in-process trainer (tools/train)
  env_steps: 200000              # count, environment steps; the last episode is finished
  wall_minutes: 55               # min, wall-clock budget of training (then final checkpoint and evaluations); 0 = none
  objects: 3                     # count, objects per training scene
  targets: 1                     # count, of which targets
  warmup_steps: 500              # count, random actions before learning starts
  batch_size: 128                # transitions per update
  updates_per_step: 1.0          # learner updates per environment step
  explore_start: {epsilon: 0.3, delta: 0.2}  # random-object probability; action noise std (action units)
  explore_end: {epsilon: 0.05, delta: 0.1}   # reached after explore_decay_steps
  explore_decay_steps: 10000     # count, environment steps of the linear decay
  eval_every_steps: 5000         # count, greedy evaluation period (0 = none)
  eval_episodes: 50              # count, fixed seeded scenes per evaluation
  log_every_updates: 200         # count, "update" metric lines period
  out_dir: "runs/latest"         # path, metrics.jsonl, config files, checkpoint/
  progress: true                 # bool, progress line on stderr
  demo_episodes: 3000            # count, scripted-expert episodes in the demo buffer (about 1 min per 1000, in the wall budget)
  eval_suite: "deploy/suites/r3.yaml"  # path, suite file for a final evaluation ("" = none)
  checkpoint_every_steps: 5000   # count, checkpoint period in environment steps (0 = end only)
  curriculum: false              # bool, Algorithm 1's curriculum decides objects, targets, exploration
  demo_starts: true              # bool, without the curriculum: demo-state starts with p_d (curriculum.demo_*), objects fixed

curriculum:                      # Algorithm 1 (common/curriculum/include/flatslide/curriculum.h)
  min_objects: 2                 # count, mu starts here (1 target, 1 obstacle)
  max_objects: 9                 # count, n
  sigma_alpha: 0.1               # unitless, sigma = sigma_alpha * (n - 1) objects
  window: 50                     # episodes, m: mu is updated every window episodes
  beta_high: 0.8                 # success rate above which mu rises
  beta_low: 0.4                  # success rate below which mu falls
  targets: third                 # third (round(n/3), as the suites) or paper (T +-1 with mu)
  demo_alpha: 0.8                # p_d = clip(1 - zeta / demo_alpha, demo_eps_1, demo_eps_2)
  demo_eps_1: 0.05               # p_d floor
  demo_eps_2: 0.5                # p_d ceiling
  demo_episodes_limit: 20000     # episodes, M_0: no demo-state starts after these
  epsilon_start: 0.1             # probability of a random object
  delta_start: 0.1               # action units, std of the action noise
  xi: 0.999                      # decay of epsilon and delta per episode once mu = max_objects
  epsilon_floor: 0.02            # epsilon never decays below this
  delta_floor: 0.05              # delta never decays below this

agent:                           # the learner; TD3 settings below serve every algorithm
  algorithm: ours                # ours | pdqn | mpdqn | qtd3 | arbitrary_td3 (docs/learning.md)
  max_objects: 9                 # count, slots of pdqn, mpdqn, arbitrary_td3: states padded to it (masked); more objects is an error
  baseline_actor_hidden: [256, 256]   # widths, actor MLP of pdqn, mpdqn, arbitrary_td3
  baseline_critic_hidden: [256, 256]  # widths, Q MLP of pdqn, mpdqn, arbitrary_td3
  actor_encoder: [128, 128]      # widths, per-object encoder of the policy
  actor_head: [128]              # widths, policy head
  critic_encoder: [128, 128]     # widths, per-object encoder of each critic
  critic_head: [128]             # widths, critic head
  layer_norm: true               # bool, LayerNorm after every hidden layer
  context_max: false             # bool, heads also see the max over the other objects' encodings (docs/learning.md); off: learned more slowly with it
  preact_penalty: 0.01           # unitless, mean(u^2) weight keeping tanh(u) unsaturated
  bc_weight: 1.0                 # unitless, Q-filtered behaviour cloning toward stored actions (ours, qtd3); 0 = the paper's actor loss
  actor_lr: 0.0003               # Adam learning rate of the policy
  critic_lr: 0.0003              # Adam learning rate of the critics
  tau: 0.005                     # unitless, Polyak factor of the target networks
  policy_delay: 2                # count, critic updates per policy update
  target_noise: 0.03             # action units, std of the target policy smoothing (0.03 of a_d is 2 mm)
  target_noise_clip: 0.1         # action units, its clip
  grad_clip: 10.0                # global gradient norm
  seed: 1                        # weight initialisation
  search_d: []                   # action units, ours: a_d offsets searched around each proposal at act time, scored by min(Q1, Q2) ([] and search_theta [] = off)
  search_theta: []               # action units (x pi rad), ours: a_theta offsets of that search
  critic_displacement: false     # bool, ours and qtd3: critics also see the slide's displacement and the slid object's edge margins after it (flatslide/critic_input.h)
  veto_drag_m: 0.005             # m, ours: act-time choice of k leaves out objects whose proposed slide the guards would cut shorter (0 = off; flatslide/per_object_td3_agent.h)
  veto_graspable: false          # bool, ours: act-time choice of k leaves out targets already graspable
  lookahead: 9                   # objects, ours: greedy acts slide the best objects by Q1 once each in a twin simulator (0 = off, the paper's act; flatslide/act_lookahead.h)
  lookahead_value: true          # bool, ours: execute the one of highest r + gamma max Q1(s'); false: the first that drops nothing and moves its object
  lookahead_depth: 1             # slides, ours, by value: 1 scores r + gamma max Q1(s'); d > 1 searches the best lookahead candidates d slides deep (lookahead^d slides per act)
  lookahead_rollout: 5           # steps, ours: each candidate is scored over this many greedy twin steps after its slide (by value: their return, then V; in actions: the least j + h(s_j)) (0 = where the slide ends alone; the actors never look ahead, cluster.yaml actor.lookahead)
  lookahead_actions: true        # bool, ours: score candidates in estimated actions (1 + least j + h(s_j) over the rollout, h the expert's cost-to-go) instead of by value
  lookahead_actions_slack: 0.25  # actions, with lookahead_actions: candidates within this many estimated actions of the fewest compete by value (0 = the fewest alone)
  lookahead_expert: true         # bool, ours: the scripted expert's act at the state joins the look-ahead's candidates, scored as they are
  lookahead_refine_d: [0.15]     # action units, ours, with lookahead_actions: the chosen slide's a_d moved by 0 and +-these ...
  lookahead_refine_theta: [0.05, 0.1] # action units (x pi rad): ... and a_theta by 0 and +-these (but both 0) compete with the candidates ([] and [] = off)
  lookahead_refine_rounds: 3     # with the refinements: while a refinement wins, its own untried refinements join, at most this many rounds (1 = the chosen candidate's alone)
  lookahead_refine_top: 2        # with the refinements: the first round refines the chosen candidate and the next this many - 1 of fewest estimated actions
  lookahead_cut: true            # bool, ours, in actions: stop a candidate's rollout once it can change no pick (exact: the same choice in fewer twin slides; off to measure it)
  margin_weight: 1               # ours: weight of the large-margin loss on the expert's choice of object, demonstration rows (0 = off, the paper's critic loss; flatslide/large_margin.h)
  margin: 0.5                    # Q units, ours: the margin by which the expert's object must lead
  bc_demo_unfiltered: true       # bool, ours: demonstration rows are cloned without the Q filter of bc_weight

replay:                          # train buffer B_t and demo buffer B_d
  capacity_transitions: 200000   # count, per buffer
  capacity_bytes: 536870912      # bytes (512 MiB), per buffer
  demo_fraction: 0.25            # fraction of every batch from B_d (when it holds demos)
  n_step: 3                      # count, steps of the n-step return
  gamma: 0.95                    # unitless, discount per step

observation:                     # what the networks see of an object
  ego_size: 8                    # px, egocentric masks are ego_size x ego_size (0 = none)
  ego_window: 0.3                # m, side of the egocentric window
  ego_coverage: true             # bool, pixels hold the fraction of their area covered (exact) instead of 0 / 1 (centre inside)
  ego_channels: [true, true, false, true, false]  # self, others, targets, table, outside
