# Tests of the candump log reader (drivers/capture/candump_*): hand-computed cases, and can-utils'
# log2long / log2asc as independent readers of the same logs (skipped when can-utils is missing).
add_executable(test_drivers_candump
  temp_file.cpp
  test_candump_can_utils.cpp
  test_candump_line.cpp
  test_candump_no_alloc.cpp
  test_candump_reader.cpp
  test_line_reader.cpp)
target_link_libraries(test_drivers_candump PRIVATE lrodom_drivers_capture GTest::gtest_main)
lrodom_target_warnings(test_drivers_candump)
gtest_discover_tests(test_drivers_candump DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
