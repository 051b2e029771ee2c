add_executable(test_drivers_io
  test_udp_socket_source_fd.cpp
  test_udp_socket_source_open.cpp
  test_udp_socket_source_receive.cpp
  test_lidar_driver_thread.cpp
  test_can_dispatcher.cpp
  test_can_driver_thread.cpp
  test_worker_thread.cpp
  test_socketcan_frame_source.cpp
  test_owned_fd.cpp)
target_link_libraries(test_drivers_io PRIVATE lrodom_drivers_io lrodom_drivers_capture
                                              GTest::gtest_main Threads::Threads)
lrodom_target_warnings(test_drivers_io)
gtest_discover_tests(test_drivers_io DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Receiver for the network-namespace replay test.
add_executable(udp_receive_probe udp_receive_probe.cpp)
target_link_libraries(udp_receive_probe PRIVATE lrodom_drivers_io)
lrodom_target_warnings(udp_receive_probe)

# Replays a real capture into a veth pair; needs root, iproute2 and tcpreplay, else skips (77).
add_test(NAME drivers_io.veth_replay
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/veth_replay_test.sh
                 $<TARGET_FILE:udp_receive_probe>
                 ${PROJECT_SOURCE_DIR}/test/data/hdl32e_real_capture.pcap)
set_tests_properties(drivers_io.veth_replay PROPERTIES LABELS root SKIP_RETURN_CODE 77 TIMEOUT 240)
