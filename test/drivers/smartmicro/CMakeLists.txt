add_executable(test_drivers_smartmicro
  test_target_list_decoder.cpp
  test_target_point.cpp
  test_radar_cycle_assembler.cpp
  test_radar_cycle_drops.cpp)
target_link_libraries(test_drivers_smartmicro PRIVATE lrodom_drivers_smartmicro GTest::gtest_main)
lrodom_target_warnings(test_drivers_smartmicro)
gtest_discover_tests(test_drivers_smartmicro DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
