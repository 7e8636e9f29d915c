# flatslide_cluster: where the distributed processes are composed: the
# settings of all of them (cluster.yaml with default.yaml and train.yaml)
# and the process programs' shared main. Above every process core; nothing
# under common/ links it.
add_library(flatslide_cluster src/cluster_config.cc src/cluster_config_dump.cc src/lab_config.cc
  src/process_main.cc)
target_include_directories(flatslide_cluster PUBLIC include)
target_link_libraries(flatslide_cluster PUBLIC flatslide_process flatslide_transport flatslide_actor
  flatslide_replay_service flatslide_learner flatslide_evaluator flatslide_trainer flatslide_config
  PRIVATE flatslide_warnings)
