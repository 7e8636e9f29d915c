flatslide_test(expert_test
  SOURCES expert_test.cc random_policy_test.cc planar_test.cc rollout_test.cc step_tally_test.cc
  LIBS flatslide_expert flatslide_scenegen)
# planar_test checks the expert's internal geometry (common/expert/src).
target_include_directories(expert_test PRIVATE ${PROJECT_SOURCE_DIR}/common/expert/src)
