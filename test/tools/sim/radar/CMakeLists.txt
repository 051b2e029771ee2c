add_executable(test_sim_radar
  test_radar_config.cpp
  test_radar_geometry.cpp
  test_target_selection.cpp
  test_multipath.cpp
  test_radar_simulator.cpp)
target_link_libraries(test_sim_radar PRIVATE lrodom_sim_radar lrodom_drivers_smartmicro
                      GTest::gtest_main)
lrodom_target_warnings(test_sim_radar)
gtest_discover_tests(test_sim_radar DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
