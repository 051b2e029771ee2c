add_executable(test_drivers_velodyne
  test_velodyne_packet.cpp
  test_packet_decoder.cpp
  test_scan_assembler.cpp
  test_lidar_host_clock.cpp
  test_velodyne_real_capture.cpp)
target_link_libraries(test_drivers_velodyne PRIVATE lrodom_drivers_velodyne lrodom_drivers_capture
                                                    GTest::gtest_main)
lrodom_target_warnings(test_drivers_velodyne)
gtest_discover_tests(test_drivers_velodyne DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The tool's report on the real capture: what it decodes and that it flags the wrong product id.
add_test(NAME tools.inspect_real_capture
         COMMAND lrodom-inspect pcap ${PROJECT_SOURCE_DIR}/test/data/hdl32e_real_capture.pcap)
set_tests_properties(tools.inspect_real_capture PROPERTIES PASS_REGULAR_EXPRESSION
  "port 2368: 84 port 8308: 16.*lidar data packets: 84 decoded.*WARNING: the packets' cadence does not fit a HDL-32E; it fits VLP-16.*position packets: 16")
add_test(NAME tools.inspect_real_capture_as_vlp16
         COMMAND lrodom-inspect pcap ${PROJECT_SOURCE_DIR}/test/data/hdl32e_real_capture.pcap
                 --model vlp16 --csv ${CMAKE_CURRENT_BINARY_DIR}/inspect_points.csv)
# A capture that is not one fails with a message and exit code 1.
add_test(NAME tools.inspect_rejects_non_capture
         COMMAND lrodom-inspect pcap ${PROJECT_SOURCE_DIR}/test/data/README.md)
set_tests_properties(tools.inspect_rejects_non_capture PROPERTIES WILL_FAIL TRUE)
