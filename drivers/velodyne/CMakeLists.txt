add_library(lrodom_drivers_velodyne STATIC
  velodyne_packet.cpp
  velodyne_model.cpp
  packet_decoder.cpp
  scan_assembler.cpp)
target_link_libraries(lrodom_drivers_velodyne PUBLIC lrodom_core_common lrodom_drivers_clock)
lrodom_target_warnings(lrodom_drivers_velodyne)
