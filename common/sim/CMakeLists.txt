add_library(flatslide_sim
  src/mj_model.cc src/model_xml.cc src/simulator.cc src/sleep.cc src/primitive.cc src/table_guard.cc
  src/table_contacts.cc)
target_include_directories(flatslide_sim PUBLIC include
  ${PROJECT_SOURCE_DIR}/common/task/include)
target_link_libraries(flatslide_sim PUBLIC flatslide_scene mujoco::mujoco
  PRIVATE flatslide_warnings)
