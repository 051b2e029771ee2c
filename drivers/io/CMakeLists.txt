# Where live bytes come from (UDP and SocketCAN sockets) and the driver threads that turn them,
# or a replayed candump log, into scans and samples in rings.
add_library(lrodom_drivers_io STATIC
  socket_options.cpp
  udp_socket_source.cpp
  socketcan_source.cpp
  replay_pacer.cpp
  lidar_datagram_source.cpp
  lidar_driver_thread.cpp
  can_dispatcher.cpp
  can_frame_source.cpp
  can_driver_thread.cpp
  worker_thread.cpp)
target_include_directories(lrodom_drivers_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_drivers_io PUBLIC lrodom_core_common lrodom_drivers_can
                                        lrodom_drivers_capture lrodom_drivers_velodyne
                                        lrodom_drivers_smartmicro lrodom_drivers_xsens
                                        Threads::Threads)
lrodom_target_warnings(lrodom_drivers_io)
