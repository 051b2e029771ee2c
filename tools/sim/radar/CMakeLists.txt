# The simulator's smartmicro-like 4D radar: ray-cast candidate scatterers, power-weighted target
# selection, the paper's noise model, clutter and multipath ghosts, encoded as the sensor's CAN
# frames with per-target truth. Moving objects give their targets Doppler; smoke is transparent.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(lrodom_sim_radar STATIC
  radar_config.cpp
  radar_geometry.cpp
  target_selection.cpp
  multipath.cpp
  radar_frames.cpp
  radar_simulator.cpp)
target_include_directories(lrodom_sim_radar PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_sim_radar PUBLIC lrodom_sim_world lrodom_sim_motion lrodom_sim_scene
                      lrodom_sim_wire Eigen3::Eigen)
lrodom_target_warnings(lrodom_sim_radar)
