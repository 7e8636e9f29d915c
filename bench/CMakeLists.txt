# Benchmarks: programs that print figures; the last line of each is one JSON
# object. Run them through deploy/bench.sh NAME.
add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE flatslide_cli flatslide_sim flatslide_scenegen flatslide_config flatslide_warnings)

flatslide_help_test(sim_bench)
flatslide_bad_flag_test(sim_bench --only 4)

add_executable(masks_bench masks_bench.cc)
target_link_libraries(masks_bench PRIVATE flatslide_cli flatslide_masks opencv_imgproc flatslide_warnings)
flatslide_help_test(masks_bench)

add_executable(expert_bench expert_bench.cc)
target_link_libraries(expert_bench PRIVATE flatslide_cli flatslide_expert flatslide_config flatslide_warnings)
target_compile_definitions(expert_bench PRIVATE FLATSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET flatslide_nn)
  add_executable(nn_bench nn_bench.cc)
  target_link_libraries(nn_bench PRIVATE flatslide_cli flatslide_nn flatslide_warnings)
  flatslide_help_test(nn_bench)
  flatslide_bad_flag_test(nn_bench --updates 0)
endif()
flatslide_help_test(expert_bench)

if(TARGET flatslide_trainer)
  add_executable(learner_bench learner_bench.cc)
  target_link_libraries(learner_bench PRIVATE flatslide_cli flatslide_trainer flatslide_scenegen flatslide_warnings)
  flatslide_help_test(learner_bench)
endif()

if(TARGET flatslide_transport)
  add_executable(transport_bench transport_bench.cc transport_bench_core.cc
    transport_bench_topics.cc transport_bench_security.cc transport_bench_proc.cc)
  target_link_libraries(transport_bench PRIVATE flatslide_cli flatslide_transport flatslide_actor
    flatslide_replay_service flatslide_weights flatslide_config flatslide_warnings)
  flatslide_help_test(transport_bench)
endif()

if(TARGET flatslide_robot_bridge)
  add_executable(perception_bench perception_bench.cc)
  target_link_libraries(perception_bench PRIVATE flatslide_cli flatslide_robot_bridge flatslide_masks flatslide_trainer
    flatslide_config opencv_imgcodecs opencv_imgproc flatslide_warnings)
  flatslide_help_test(perception_bench)
endif()
