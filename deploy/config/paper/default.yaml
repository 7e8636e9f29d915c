# The paper's task as it is written: the world of deploy/config/default.yaml
# (every key absent here keeps its value there) without what we added to it.
# With train.yaml beside it, the paper profile of deploy/reproduce.sh:
#   deploy/run_local.sh --actors 2 --config deploy/config/paper/default.yaml \
#     --train-config deploy/config/paper/train.yaml
# What stays ours because the paper leaves it open is listed in docs/learning.md
# ("The paper profile").

seed: 1

primitive:
  d_min: 0.0                   # m, the paper states no shortest drag
  keep_on_table: false         # bool, no table guard: a drag may carry an object off the table
  guard_shoved: false          # bool, no guard of the objects a slide shoves

reward:                        # the paper's r = r_sparse + r_e (eq. 8, 9)
  extra_reading: toward_t1     # section 4.3 read literally: distances to T1's goal position
  fall_penalty: 0.0            # no fall penalty
  shaping_weight: 0.0          # no shaping term
