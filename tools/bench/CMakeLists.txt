# lrodom-bench: lrodom's algorithms over simulated runs (tools/sim), or recorded captures,
# decoded by the project's drivers and graded against the simulator's labels and ground truth.
add_library(lrodom_bench STATIC
  bench_report.cpp
  selector_bench.cpp
  lio_bench.cpp
  scan_log.cpp
  sensor_setup.cpp
  sim_cache.cpp)
target_include_directories(lrodom_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_bench
  PUBLIC lrodom_core_pipeline lrodom_core_fusion lrodom_core_radar lrodom_eval
         lrodom_drivers_capture lrodom_drivers_velodyne lrodom_drivers_io lrodom_sim_runner
         lrodom_sim_scenario lrodom_sim_labels lrodom_daemon_config lrodom_daemon_runtime)
lrodom_target_warnings(lrodom_bench)

add_executable(lrodom-bench lrodom_bench_main.cpp)
target_link_libraries(lrodom-bench PRIVATE lrodom_bench)
lrodom_target_warnings(lrodom-bench)
