add_executable(test_drivers_xsens
  test_mti_can_fields.cpp
  test_imu_sample_assembler.cpp)
target_link_libraries(test_drivers_xsens PRIVATE lrodom_drivers_xsens GTest::gtest_main)
lrodom_target_warnings(test_drivers_xsens)
gtest_discover_tests(test_drivers_xsens DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Its own binary: it replaces the global operator new to count allocations.
add_executable(test_drivers_xsens_no_allocation test_no_allocation.cpp)
target_link_libraries(test_drivers_xsens_no_allocation PRIVATE lrodom_drivers_xsens
                                                               GTest::gtest_main)
lrodom_target_warnings(test_drivers_xsens_no_allocation)
gtest_discover_tests(test_drivers_xsens_no_allocation DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
