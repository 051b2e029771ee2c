add_executable(test_tools_eval
  test_tum_trajectory.cpp
  test_association.cpp
  test_alignment.cpp
  test_error_statistics.cpp
  test_trajectory_metrics.cpp
  test_evaluate.cpp
  test_eval_report.cpp
  test_lrodom_eval_cli.cpp)
target_link_libraries(test_tools_eval PRIVATE lrodom_eval GTest::gtest_main)
# The command-line tests run the real binary.
target_compile_definitions(test_tools_eval PRIVATE LRODOM_EVAL_BINARY="$<TARGET_FILE:lrodom-eval>")
add_dependencies(test_tools_eval lrodom-eval)
lrodom_target_warnings(test_tools_eval)
gtest_discover_tests(test_tools_eval DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
