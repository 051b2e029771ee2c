find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(lrodom_core_fusion STATIC
  point_grid.cpp
  range_image.cpp
  radar_sectors.cpp
  degeneracy_detector.cpp
  dynamic_point_filter.cpp
  moving_target_confirmation.cpp
  body_motion.cpp
  fusion_input.cpp
  input_selector.cpp)
target_include_directories(lrodom_core_fusion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_core_fusion PUBLIC lrodom_core_common lrodom_core_radar
                                                Eigen3::Eigen)
lrodom_target_warnings(lrodom_core_fusion)
