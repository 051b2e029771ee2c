add_executable(test_sim_wire
  test_pcap_writer.cpp
  test_vlp16_encoder.cpp
  test_candump_writer.cpp
  test_can_bus_clock.cpp
  test_smartmicro_encoder.cpp
  test_xsens_encoder.cpp)
target_link_libraries(test_sim_wire PRIVATE lrodom_sim_wire lrodom_drivers_capture
                      lrodom_drivers_velodyne lrodom_drivers_smartmicro lrodom_drivers_xsens
                      GTest::gtest_main)
lrodom_target_warnings(test_sim_wire)
gtest_discover_tests(test_sim_wire DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
