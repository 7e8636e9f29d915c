# flatslide_sim_types: the simulator's plain-data headers (sim_config.h,
# sim_actions.h), for the libraries that describe or store scenes and actions
# without running MuJoCo.
add_library(flatslide_sim_types INTERFACE)
target_include_directories(flatslide_sim_types INTERFACE include
  # sim_config.h's task settings and ObjectState (task.h) are plain data too.
  ${PROJECT_SOURCE_DIR}/common/task/include)
target_link_libraries(flatslide_sim_types INTERFACE flatslide_scene flatslide_geometry)

# flatslide_sim: the MuJoCo 2.2 model, the pusher and the sliding primitive.
add_library(flatslide_sim
  src/mj_model.cc src/model_xml.cc src/simulator.cc src/sleep.cc src/primitive.cc src/slide_plan.cc src/table_guard.cc
  src/table_contacts.cc)
target_include_directories(flatslide_sim PUBLIC include)
target_link_libraries(flatslide_sim PUBLIC flatslide_sim_types flatslide_scene mujoco::mujoco
  PRIVATE flatslide_warnings)
