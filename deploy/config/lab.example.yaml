# A lab of three machines for deploy/run_host.sh: copy it, put in your hosts'
# names (`hostname -s`) and addresses, and run on each machine
#   deploy/run_host.sh --lab deploy/config/my_lab.yaml
# Keys: flatslide/lab_config.h (cluster/include). Every host starts from
# cluster_config and gets its own transport: every host as a peer, its address
# to listen on.

cluster_config: deploy/config/cluster.yaml  # path (relative to the repository root): the run's settings
domain_id: 0                 # DDS domain of the run (another run on the same network needs another)
discovery: peers             # peers (static list, no multicast) | server
# server: "10.0.0.1:11811"   # discovery: server; start `fastdds discovery -i 0 -l 10.0.0.1 -p 11811` there first

hosts:
  - name: learner-box        # the replay, the learner and the evaluator: the memory and most updates
    address: 10.0.0.1
    roles: [replay, learner, evaluator]
  - name: sim-a              # actors only: one core each
    address: 10.0.0.2
    actors: 4
  - name: sim-b
    address: 10.0.0.3
    actors: 4
