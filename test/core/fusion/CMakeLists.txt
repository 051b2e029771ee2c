add_executable(test_core_fusion
  test_point_grid.cpp
  test_radar_sectors.cpp
  test_degeneracy_detector.cpp
  test_line_of_sight.cpp
  test_dynamic_point_filter.cpp
  test_moving_target_confirmation.cpp
  test_body_motion.cpp
  test_input_selector.cpp)
target_link_libraries(test_core_fusion PRIVATE lrodom_core_fusion GTest::gtest_main)
lrodom_target_warnings(test_core_fusion)
gtest_discover_tests(test_core_fusion DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Its own binary: it replaces the global operator new to count allocations.
add_executable(test_core_fusion_alloc test_selector_no_allocation.cpp)
target_link_libraries(test_core_fusion_alloc PRIVATE lrodom_core_fusion GTest::gtest_main)
lrodom_target_warnings(test_core_fusion_alloc)
gtest_discover_tests(test_core_fusion_alloc DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

if(LRODOM_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_input_selector bench_input_selector.cpp)
  target_link_libraries(bench_input_selector PRIVATE lrodom_core_fusion benchmark::benchmark)
  lrodom_target_warnings(bench_input_selector)
endif()
