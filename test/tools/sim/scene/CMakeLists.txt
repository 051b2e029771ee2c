add_executable(test_sim_scene
  test_moving_object.cpp
  test_moving_objects.cpp
  test_moving_objects_snapshot.cpp
  test_smoke_volume.cpp
  test_smoke_field.cpp)
target_link_libraries(test_sim_scene PRIVATE lrodom_sim_scene GTest::gtest_main)
lrodom_target_warnings(test_sim_scene)
gtest_discover_tests(test_sim_scene DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
