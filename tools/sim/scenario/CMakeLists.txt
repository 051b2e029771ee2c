# Scenario files for lrodom-sim: YAML (with `base:` inheritance) into a built Scenario, for the
# ScenarioRunner. The built-in scenarios live in config/scenarios.
find_package(yaml-cpp REQUIRED)

add_library(lrodom_sim_scenario STATIC
  scenario_file.cpp
  materials.cpp
  world_builder.cpp
  wall_builder.cpp
  rounded_polyline.cpp
  scene_builder.cpp
  sensor_builder.cpp
  scenario_loader.cpp)
target_include_directories(lrodom_sim_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(lrodom_sim_scenario
  PRIVATE LRODOM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/config/scenarios")
target_link_libraries(lrodom_sim_scenario
  PUBLIC lrodom_sim_lidar lrodom_sim_radar lrodom_sim_scene lrodom_sim_motion lrodom_sim_world
         lrodom_sim_wire lrodom_daemon_config yaml-cpp)
lrodom_target_warnings(lrodom_sim_scenario)
