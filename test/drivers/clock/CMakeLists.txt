add_executable(test_drivers_clock test_clock_mapper.cpp)
target_link_libraries(test_drivers_clock PRIVATE lrodom_drivers_clock lrodom_drivers_xsens
                                                 GTest::gtest_main)
lrodom_target_warnings(test_drivers_clock)
gtest_discover_tests(test_drivers_clock DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
