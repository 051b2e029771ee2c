add_executable(test_core_pipeline test_odometry_pipeline.cpp)
target_link_libraries(test_core_pipeline PRIVATE lrodom_core_pipeline GTest::gtest_main)
lrodom_target_warnings(test_core_pipeline)
gtest_discover_tests(test_core_pipeline DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Eigen-free and small, so that the ThreadSanitizer stage builds it quickly.
add_executable(test_core_input_merger test_input_merger.cpp)
target_link_libraries(test_core_input_merger PRIVATE lrodom_core_input_merger GTest::gtest_main
                                                          Threads::Threads)
lrodom_target_warnings(test_core_input_merger)
gtest_discover_tests(test_core_input_merger DISCOVERY_MODE PRE_TEST)
