find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(lrodom_core_lio STATIC
  voxel_downsample.cpp
  voxel_map.cpp
  imu_propagation.cpp
  imu_initializer.cpp
  plane_fit.cpp
  localizability.cpp
  radar_velocity_model.cpp
  lio_filter.cpp)
target_include_directories(lrodom_core_lio PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_core_lio PUBLIC lrodom_core_common lrodom_core_fusion lrodom_core_radar
                                             Eigen3::Eigen)
lrodom_target_warnings(lrodom_core_lio)
