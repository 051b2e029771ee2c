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

add_executable(bench_candump bench_candump.cpp)
target_link_libraries(bench_candump PRIVATE lrodom_drivers_capture benchmark::benchmark)
lrodom_target_warnings(bench_candump)

add_executable(bench_radar_cycle bench_radar_cycle.cpp)
target_link_libraries(bench_radar_cycle PRIVATE lrodom_drivers_smartmicro benchmark::benchmark)
target_include_directories(bench_radar_cycle PRIVATE ${PROJECT_SOURCE_DIR})
lrodom_target_warnings(bench_radar_cycle)

add_executable(bench_imu_frames bench_imu_frames.cpp)
target_link_libraries(bench_imu_frames PRIVATE lrodom_drivers_xsens benchmark::benchmark)
target_include_directories(bench_imu_frames PRIVATE ${PROJECT_SOURCE_DIR})
lrodom_target_warnings(bench_imu_frames)
