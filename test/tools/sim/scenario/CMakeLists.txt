add_executable(test_sim_scenario
  test_scenario_loader.cpp
  test_builtin_scenarios.cpp
  test_walls.cpp)
target_link_libraries(test_sim_scenario PRIVATE lrodom_sim_scenario GTest::gmock GTest::gtest_main)
lrodom_target_warnings(test_sim_scenario)
gtest_discover_tests(test_sim_scenario DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
