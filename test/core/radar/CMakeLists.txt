add_executable(test_core_radar test_radar_noise_model.cpp test_ego_velocity_config.cpp
                               test_ego_velocity.cpp test_ego_velocity_noise.cpp)
target_link_libraries(test_core_radar PRIVATE lrodom_core_radar GTest::gtest_main)
lrodom_target_warnings(test_core_radar)
gtest_discover_tests(test_core_radar DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Its own binary: it replaces the global operator new/delete to count allocations.
add_executable(test_core_radar_alloc test_ego_velocity_alloc.cpp)
target_link_libraries(test_core_radar_alloc PRIVATE lrodom_core_radar GTest::gtest_main)
lrodom_target_warnings(test_core_radar_alloc)
gtest_discover_tests(test_core_radar_alloc DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

if(LRODOM_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_ego_velocity bench_ego_velocity.cpp)
  target_link_libraries(bench_ego_velocity PRIVATE lrodom_core_radar benchmark::benchmark)
  lrodom_target_warnings(bench_ego_velocity)
endif()
