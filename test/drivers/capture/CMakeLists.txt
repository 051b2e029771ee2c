add_executable(test_drivers_capture
  capture_files.cpp
  test_bytes.cpp
  test_capture_stats.cpp
  test_ip_decoder.cpp
  test_ipv4_reassembler.cpp
  test_link_layer.cpp
  test_pcap_udp_reader.cpp
  test_pcap_udp_reader_pcapng.cpp
  test_real_capture.cpp)
target_link_libraries(test_drivers_capture PRIVATE lrodom_drivers_capture GTest::gtest_main)
lrodom_target_warnings(test_drivers_capture)
gtest_discover_tests(test_drivers_capture DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
