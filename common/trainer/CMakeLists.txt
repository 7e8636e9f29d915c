# flatslide_trainer: environment, replay and learner in one process.
add_library(flatslide_trainer src/trainer.cc src/metrics.cc src/train_settings.cc
  src/best_weights.cc)
target_include_directories(flatslide_trainer PUBLIC include PRIVATE src)
target_link_libraries(flatslide_trainer PUBLIC flatslide_algo flatslide_config flatslide_curriculum
  PRIVATE flatslide_scenegen flatslide_fsutil flatslide_warnings)
