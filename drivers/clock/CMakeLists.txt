# Sensor clocks onto the host time base: the clock mapper the IMU's sample counter and the
# LiDAR's free-running clock go through (docs/clock_mapping.md).
add_library(lrodom_drivers_clock STATIC clock_mapper.cpp)
target_include_directories(lrodom_drivers_clock PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_drivers_clock PUBLIC lrodom_core_common)
lrodom_target_warnings(lrodom_drivers_clock)
