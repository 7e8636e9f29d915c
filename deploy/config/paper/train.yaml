# The paper's method as it is written: the learner of deploy/config/train.yaml
# (every key absent here keeps its value there) without what we added to it.
# The world is default.yaml beside this file; both together are the paper
# profile of deploy/reproduce.sh (docs/learning.md, "The paper profile").

agent:
  bc_weight: 0.0                 # the paper's actor loss alone: no behaviour cloning
  bc_demo_unfiltered: false      # (no cloning of demonstration rows either)
  margin_weight: 0.0             # the paper's critic loss alone: no large-margin term
  critic_displacement: false     # critics see (s, o^k, x^k) only
  veto_drag_m: 0.0               # k* = argmax Q over every slidable object: no act-time veto
  veto_graspable: false
  lookahead: 0                   # k* = argmax Q: no act-time look-ahead in a twin simulator
  search_d: []                   # x^k = pi(s, o^k): no act-time search around it
  search_theta: []
