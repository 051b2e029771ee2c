# Vehicle motion for lrodom-sim: the true trajectory, the IMU that rides on it, and the TUM
# ground-truth writer.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(lrodom_sim_motion STATIC
  path.cpp
  speed_profile.cpp
  trajectory.cpp
  imu_model.cpp
  tum_writer.cpp)
target_include_directories(lrodom_sim_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_sim_motion PUBLIC Eigen3::Eigen)
lrodom_target_warnings(lrodom_sim_motion)
