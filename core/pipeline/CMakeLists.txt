# The input merger is apart so that its threaded tests build without Eigen (the ThreadSanitizer
# stage builds only them and the ring's).
add_library(lrodom_core_input_merger STATIC input_merger.cpp)
target_include_directories(lrodom_core_input_merger PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_core_input_merger PUBLIC lrodom_core_common)
lrodom_target_warnings(lrodom_core_input_merger)

add_library(lrodom_core_pipeline STATIC odometry_pipeline.cpp)
target_include_directories(lrodom_core_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_core_pipeline PUBLIC lrodom_core_input_merger lrodom_core_lio
                                                  lrodom_core_fusion lrodom_core_radar)
lrodom_target_warnings(lrodom_core_pipeline)
