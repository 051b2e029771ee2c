find_package(yaml-cpp REQUIRED)

add_executable(test_sim_runner
  test_can_bus_arbiter.cpp
  test_nmea_rmc.cpp
  test_paced_clock.cpp
  test_run_lidar.cpp
  test_run_can.cpp
  test_run_outputs.cpp
  test_run_builtin.cpp
  test_scan_labels.cpp)
target_link_libraries(test_sim_runner PRIVATE lrodom_sim_runner lrodom_sim_scenario lrodom_sim_labels
                      lrodom_drivers_capture
                      lrodom_drivers_velodyne lrodom_drivers_io yaml-cpp GTest::gtest_main)
lrodom_target_warnings(test_sim_runner)
gtest_discover_tests(test_sim_runner DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

if(LRODOM_BENCH)
  add_executable(bench_sim_scenario bench_sim_scenario.cpp)
  target_link_libraries(bench_sim_scenario PRIVATE lrodom_sim_runner lrodom_sim_scenario)
  lrodom_target_warnings(bench_sim_scenario)
endif()
