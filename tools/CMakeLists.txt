# Command-line tools. Each prints its usage with --help.

# make_suites: generates the evaluation suites deploy/suites/*.yaml.
add_executable(make_suites make_suites.cc)
target_link_libraries(make_suites PRIVATE flatslide_cli flatslide_scenegen flatslide_config flatslide_warnings)

# render_scene: a scene file or one scene of a suite file to PNG.
add_executable(render_scene render_scene.cc)
target_link_libraries(render_scene
  PRIVATE flatslide_cli flatslide_render flatslide_scenegen flatslide_config opencv_imgcodecs flatslide_warnings)

flatslide_help_test(make_suites)
flatslide_bad_flag_test(make_suites --only x9)
flatslide_help_test(render_scene)
flatslide_bad_flag_test(render_scene --index 1.5)

# run_episode: one episode of a policy, drawn step by step, plus its masks.
if(TARGET flatslide_expert AND TARGET flatslide_trainer)
  add_executable(run_episode run_episode.cc)
  target_link_libraries(run_episode PRIVATE flatslide_cli flatslide_trainer flatslide_expert flatslide_render
    flatslide_masks flatslide_config opencv_imgcodecs flatslide_warnings)
  flatslide_help_test(run_episode)
endif()

# train: the in-process trainer.
if(TARGET flatslide_trainer)
  add_executable(train train.cc)
  target_link_libraries(train PRIVATE flatslide_cli flatslide_trainer flatslide_warnings)
  flatslide_help_test(train)
  flatslide_bad_flag_test(train --steps 12x)
endif()

# plot_metrics: the learning curve of a run as a PNG.
add_executable(plot_metrics plot_metrics.cc)
target_link_libraries(plot_metrics PRIVATE flatslide_cli opencv_imgproc opencv_imgcodecs flatslide_warnings)
flatslide_help_test(plot_metrics)

# evaluate: a trained agent (checkpoint) or the expert on the suites.
if(TARGET flatslide_algo)
  add_executable(evaluate evaluate.cc)
  target_link_libraries(evaluate PRIVATE flatslide_cli flatslide_trainer flatslide_algo flatslide_config
    flatslide_weights flatslide_warnings)
  flatslide_help_test(evaluate)
  flatslide_bad_flag_test(evaluate --episodes abc)
  # export_weights: a checkpoint's acting networks as one file (models/).
  add_executable(export_weights export_weights.cc)
  target_link_libraries(export_weights PRIVATE flatslide_cli flatslide_trainer flatslide_algo
    flatslide_config flatslide_weights flatslide_warnings)
  flatslide_help_test(export_weights)
endif()

# monitor: the distributed run's progress line (status and eval topics).
if(TARGET flatslide_cluster)
  add_executable(monitor monitor.cc)
  target_link_libraries(monitor PRIVATE flatslide_cli flatslide_cluster flatslide_warnings)
  flatslide_help_test(monitor)
  flatslide_bad_flag_test(monitor --timeout abc)
  flatslide_bad_flag_test(monitor --domain 300)
endif()

# q_probe: a learned agent's proposals and Q values, against the expert's action.
if(TARGET flatslide_expert AND TARGET flatslide_trainer)
  add_executable(q_probe q_probe.cc)
  target_link_libraries(q_probe PRIVATE flatslide_cli flatslide_trainer flatslide_expert flatslide_algo
    flatslide_config flatslide_warnings)
  flatslide_help_test(q_probe)
endif()

# record_demos: the distributed run's demonstration buffer made beforehand.
if(TARGET flatslide_cluster)
  find_package(Threads REQUIRED)
  add_executable(record_demos record_demos.cc)
  target_link_libraries(record_demos PRIVATE flatslide_cli flatslide_cluster Threads::Threads flatslide_warnings)
  flatslide_help_test(record_demos)
  flatslide_bad_flag_test(record_demos --threads 0)
endif()
# check_config: a run's three config files read as the processes read them.
if(TARGET flatslide_cluster)
  add_executable(check_config check_config.cc)
  target_link_libraries(check_config PRIVATE flatslide_cli flatslide_cluster flatslide_warnings)
  flatslide_help_test(check_config)
  # lab_host: one host's part of a lab file (deploy/run_host.sh).
  add_executable(lab_host lab_host.cc)
  target_link_libraries(lab_host PRIVATE flatslide_cli flatslide_cluster flatslide_warnings)
  flatslide_help_test(lab_host)
endif()
# fall_anatomy: how a trained agent's episodes end, and where its target slides aimed.
if(TARGET flatslide_algo)
  add_executable(fall_anatomy fall_anatomy.cc)
  target_link_libraries(fall_anatomy PRIVATE flatslide_cli flatslide_trainer flatslide_algo flatslide_config
    flatslide_warnings)
  flatslide_help_test(fall_anatomy)
endif()

# guard_probe: each target of a suite slid d_max straight at each graspable edge.
if(TARGET flatslide_env)
  add_executable(guard_probe guard_probe.cc)
  target_link_libraries(guard_probe PRIVATE flatslide_cli flatslide_env flatslide_scenegen flatslide_config
    flatslide_warnings)
  flatslide_help_test(guard_probe)
endif()

# step_tally: what the steps of a policy's episodes did, by how the episodes ended.
if(TARGET flatslide_trainer)
  add_executable(step_tally step_tally.cc)
  target_link_libraries(step_tally PRIVATE flatslide_cli flatslide_trainer flatslide_algo
    flatslide_expert flatslide_config flatslide_weights flatslide_warnings)
  flatslide_help_test(step_tally)
  flatslide_bad_flag_test(step_tally --episodes abc)
endif()

# offline_train: the imitation ceiling, an agent trained on B_d alone.
if(TARGET flatslide_cluster)
  add_executable(offline_train offline_train.cc)
  target_link_libraries(offline_train PRIVATE flatslide_cli flatslide_cluster flatslide_warnings)
  flatslide_help_test(offline_train)
  flatslide_bad_flag_test(offline_train --updates 0)
endif()
