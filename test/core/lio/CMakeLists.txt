add_executable(test_core_lio
  test_voxel_map.cpp
  test_voxel_downsample.cpp
  test_lio_models.cpp
  test_imu_initializer.cpp
  test_lio_filter.cpp
  test_localizability.cpp)
target_link_libraries(test_core_lio PRIVATE lrodom_core_lio GTest::gtest_main)
lrodom_target_warnings(test_core_lio)
gtest_discover_tests(test_core_lio DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Its own binary: it replaces the global operator new to count allocations. The scan is the
# fusion tests' synthetic street, whose header needs the radar types.
add_executable(test_core_lio_alloc test_voxel_map_no_allocation.cpp)
target_link_libraries(test_core_lio_alloc PRIVATE lrodom_core_lio lrodom_core_radar
                                                  GTest::gtest_main)
lrodom_target_warnings(test_core_lio_alloc)
gtest_discover_tests(test_core_lio_alloc DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

if(LRODOM_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_voxel_map bench_voxel_map.cpp)
  target_link_libraries(bench_voxel_map PRIVATE lrodom_core_lio lrodom_core_radar
                                                benchmark::benchmark)
  lrodom_target_warnings(bench_voxel_map)
endif()
