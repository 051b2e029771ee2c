add_executable(test_tools_bench test_selector_on_sim.cpp test_sensor_setup.cpp test_lio_tunnel.cpp)
target_link_libraries(test_tools_bench PRIVATE lrodom_bench lrodom_sim_runner lrodom_sim_labels
                      GTest::gtest_main)
lrodom_target_warnings(test_tools_bench)
gtest_discover_tests(test_tools_bench DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Its own binary: it replaces the global operator new to count the odometry's allocations.
add_executable(test_tools_lio test_lio_on_sim.cpp)
target_link_libraries(test_tools_lio PRIVATE lrodom_bench lrodom_sim_runner lrodom_sim_labels
                      GTest::gtest_main)
lrodom_target_warnings(test_tools_lio)
gtest_discover_tests(test_tools_lio DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES TIMEOUT 1500)
