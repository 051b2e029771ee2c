add_executable(test_core_common test_spsc_ring.cpp test_lidar_scan.cpp)
target_link_libraries(test_core_common PRIVATE lrodom_core_common GTest::gtest_main Threads::Threads)
lrodom_target_warnings(test_core_common)
gtest_discover_tests(test_core_common DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
