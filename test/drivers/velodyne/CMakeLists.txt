add_executable(test_drivers_velodyne
  test_velodyne_packet.cpp
  test_packet_decoder.cpp
  test_scan_assembler.cpp)
target_link_libraries(test_drivers_velodyne PRIVATE lrodom_drivers_velodyne GTest::gtest_main)
lrodom_target_warnings(test_drivers_velodyne)
gtest_discover_tests(test_drivers_velodyne DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
