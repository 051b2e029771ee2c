add_executable(test_drivers_socketcan
  test_can_error.cpp
  test_reopen_backoff.cpp
  test_socketcan_source_fd.cpp
  test_socketcan_source_reopen.cpp
  test_socketcan_source_open.cpp
  test_socketcan_vcan.cpp)
target_link_libraries(test_drivers_socketcan PRIVATE lrodom_drivers_io GTest::gtest_main
                                                     Threads::Threads)
# The reopen tests make recvmmsg fail with ENETDOWN, ENODEV or ENXIO, which no socket that a test
# can create reports: the linker routes the source's calls through a wrapper in the test.
target_link_options(test_drivers_socketcan PRIVATE -Wl,--wrap=recvmmsg)
lrodom_target_warnings(test_drivers_socketcan)
gtest_discover_tests(test_drivers_socketcan DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
