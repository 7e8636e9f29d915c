# flatslide_cluster: the distributed system's settings (cluster.yaml) and
# what every process main shares (signals, heartbeat, logging, command line).
add_library(flatslide_cluster src/cluster_config.cc src/cluster_config_dump.cc src/process.cc)
target_include_directories(flatslide_cluster PUBLIC include)
target_link_libraries(flatslide_cluster PUBLIC flatslide_transport flatslide_actor
  flatslide_replay_service flatslide_learner flatslide_evaluator flatslide_trainer flatslide_config
  PRIVATE flatslide_cli flatslide_warnings)
