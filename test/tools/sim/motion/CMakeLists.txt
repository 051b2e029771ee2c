add_executable(test_sim_motion
  test_trajectory.cpp
  test_speed_profile.cpp
  test_imu_model.cpp
  test_tum_writer.cpp)
target_link_libraries(test_sim_motion PRIVATE lrodom_sim_motion GTest::gtest_main)
lrodom_target_warnings(test_sim_motion)
gtest_discover_tests(test_sim_motion DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
