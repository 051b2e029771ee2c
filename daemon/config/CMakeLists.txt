# lrodomd.yaml: one loader for the daemon, the bench and the tests, and the YAML reader (key
# paths, allowed values, unknown keys) that the simulator's scenario files share.
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_library(lrodom_daemon_config STATIC
  yaml_map.cpp
  extrinsic.cpp
  sensors_config.cpp
  odometry_config.cpp
  runtime_config.cpp
  dds_config.cpp
  driver_settings.cpp
  lrodomd_config.cpp)
target_include_directories(lrodom_daemon_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_daemon_config
  PUBLIC lrodom_core_pipeline lrodom_drivers_velodyne lrodom_drivers_smartmicro
         lrodom_drivers_xsens lrodom_drivers_io yaml-cpp Eigen3::Eigen)
lrodom_target_warnings(lrodom_daemon_config)
