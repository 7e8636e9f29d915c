# flatslide cluster settings: the distributed system's processes and how they
# find each other. The world is default.yaml; networks, replay buffer sizes,
# n-step, observation and curriculum are train.yaml's (the same as the
# in-process trainer). Every key is optional: an absent key keeps the value
# shown here. Reference: docs/distributed.md.

run_dir: "runs/cluster"          # path: metrics.jsonl, evals.jsonl, checkpoint/, replay/, logs/
status_period: 1.0               # s, heartbeat period of every process
learner_silence: 30.0            # s without learner heartbeats before an actor says so
algorithm1: true                 # bool, Algorithm 1 (curriculum, demonstrations, demo-state starts)

transport:                       # Fast DDS 2.9; QoS profiles in deploy/dds/profiles.xml
  domain_id: 0                   # DDS domain (0-232); runs on one network need distinct ones
  discovery: multicast           # multicast | peers (static list, no multicast) | server
  peers: []                      # peers: IPv4 addresses of the other hosts
  # listen_address: 10.0.0.2     # peers/server: this host's IPv4 address (absent = any)
  # server: "10.0.0.1:11811"     # server: the address of `fastdds discovery -i 0 -l IP -p PORT -b`
  shared_memory: false           # bool, shared memory between processes of one host (off: see docs/distributed.md)
  # topic_prefix: flatslide      # topics "<prefix>/<kind>"; "rt/flatslide" = ROS 2's names (/flatslide/<kind>)
  type_object: true              # bool, endpoints announce their XTypes type objects, so other DDS tools see our types
  security: off                  # DDS-Security: off | auth (PKI-DH) | access (+ signed governance and permissions) | encrypt (+ AES-GCM payloads)
  # security_dir: "runs/security"  # auth/access/encrypt: the folder of deploy/security/make_pki.sh

actor:
  publish_every_transitions: 8   # count, a batch leaves when this full or at an episode end (small: a rate-limited replay pauses actors in short steps)
  objects: 9                     # count, objects per scene when algorithm1 is off
  targets: 3                     # count, targets per scene when algorithm1 is off
  explore: {epsilon: 0.1, delta: 0.1}  # when algorithm1 is off: random-object probability, noise std
  demo_max_back: 3               # actions, demo-state starts at most this far before the end
  greedy_every: 4                # every k-th episode without exploration (measures zeta); 0 = none
  lookahead: false               # bool, actors act with train.yaml's agent.lookahead too (off: it costs their throughput; the evaluator and the bridge use it)

replay:
  pending_limit: 4096            # transitions queued for the rate limiter before actors pause
  demo_episodes: 8000            # count, expert demonstrations in B_d at a fresh start (1000 per object count 2-9)
  demo_file: "runs/demos/b_d.replay"  # path, B_d made beforehand (tools/record_demos; run_local.sh makes it when it does not match); "" = none
  demo_seed: 0                   # the expert recorder's seed; 0 = the world seed's own (seed ^ 0xD3D0); fixed: seeds share one B_d
  samples_per_insert: 192        # train samples per inserted transition (Reverb's ratio): 2 updates of 128 with 25% demos
  tolerance: 4096                # samples, how far sampling may lead or lag the ratio
  min_size_to_sample: 1000       # transitions in B_t before the first batch

learner:
  batch_size: 128                # transitions per update
  publish_every_updates: 50      # K, weights published every K updates
  checkpoint_every_updates: 5000 # count, checkpoint (and replay snapshot) period; 0 = on stop only
  max_updates: 0                 # count, stop after this many (0 = until stopped)
  broadcast_every_episodes: 10   # count, curriculum state published at least this often
  zeta_from_greedy: true         # bool, only the actors' greedy episodes measure zeta
  log_every_updates: 200         # count, "update" lines in metrics.jsonl

evaluator:
  every_versions: 100            # E, evaluate weight versions E, 2E, 3E, ...
  suites: [r3, r6, r9, c3, c6, c9]  # names of deploy/suites/*.yaml
  suites_dir: "deploy/suites"    # relative to the repository root unless absolute
  episodes_per_suite: 20         # count, first scenes of each suite (0 = every scene)
  rollout: false                 # bool, act as train.yaml's agent says (off: by value over at most 3 candidates, one slide each, for a fraction of the time per act; tools/evaluate and the bridge act as train.yaml says)
