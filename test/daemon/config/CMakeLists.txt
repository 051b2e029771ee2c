add_executable(test_daemon_config
  test_yaml_map.cpp
  test_sensors_config.cpp
  test_odometry_config.cpp
  test_runtime_config.cpp
  test_dds_config.cpp
  test_driver_settings.cpp
  test_lrodomd_yaml.cpp)
target_link_libraries(test_daemon_config PRIVATE lrodom_daemon_config GTest::gtest_main)
target_compile_definitions(test_daemon_config
  PRIVATE LRODOM_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
lrodom_target_warnings(test_daemon_config)
gtest_discover_tests(test_daemon_config DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
