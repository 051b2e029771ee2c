# The VLP-16 sensor model of lrodom-sim: firings cast through the world along the true
# trajectory, through the dynamic scene (moving objects, smoke), written as the sensor's data
# packets, with the truth per record.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(lrodom_sim_lidar STATIC lidar_return_model.cpp lidar_simulator.cpp)
target_include_directories(lrodom_sim_lidar PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_sim_lidar
  PUBLIC lrodom_sim_wire lrodom_sim_motion lrodom_sim_world lrodom_sim_scene lrodom_core_common
         Eigen3::Eigen)
lrodom_target_warnings(lrodom_sim_lidar)
