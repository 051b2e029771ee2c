# lrodom-eval: trajectories graded against ground truth. The library is what lrodom-bench runs
# in-process; the executable reads TUM files.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(lrodom_eval STATIC
  tum_trajectory.cpp
  association.cpp
  alignment.cpp
  error_statistics.cpp
  trajectory_metrics.cpp
  evaluate.cpp
  eval_report.cpp)
target_include_directories(lrodom_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_eval PUBLIC Eigen3::Eigen)
lrodom_target_warnings(lrodom_eval)

add_executable(lrodom-eval lrodom_eval_main.cpp)
target_link_libraries(lrodom-eval PRIVATE lrodom_eval)
lrodom_target_warnings(lrodom-eval)
