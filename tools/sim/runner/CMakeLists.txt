# lrodom-sim's scenario runner: the LiDAR capture, the CAN log and the ground truth of a scenario,
# each streamed to its file, and the labels and configs that go with them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_library(lrodom_sim_runner STATIC
  can_bus_arbiter.cpp
  can_log_pass.cpp
  imu_frames.cpp
  lidar_capture_pass.cpp
  nmea_rmc.cpp
  scan_labels.cpp
  scenario_runner.cpp
  sensor_config_writer.cpp
  text_output.cpp
  truth_pass.cpp)
target_include_directories(lrodom_sim_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_sim_runner
  PUBLIC lrodom_sim_lidar lrodom_sim_radar lrodom_sim_scene lrodom_sim_motion lrodom_sim_world
         lrodom_sim_wire Eigen3::Eigen Threads::Threads)
lrodom_target_warnings(lrodom_sim_runner)
