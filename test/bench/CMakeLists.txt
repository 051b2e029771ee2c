find_package(benchmark REQUIRED)
find_package(Boost REQUIRED)  # boost::lockfree, as a comparison in bench_spsc_ring only

add_executable(bench_spsc_ring bench_spsc_ring.cpp)
target_link_libraries(bench_spsc_ring PRIVATE lrodom_core_common benchmark::benchmark
                                              Boost::headers Threads::Threads)
lrodom_target_warnings(bench_spsc_ring)

add_executable(bench_velodyne_decode bench_velodyne_decode.cpp)
target_link_libraries(bench_velodyne_decode PRIVATE lrodom_drivers_velodyne benchmark::benchmark)
target_include_directories(bench_velodyne_decode PRIVATE ${PROJECT_SOURCE_DIR})
lrodom_target_warnings(bench_velodyne_decode)
