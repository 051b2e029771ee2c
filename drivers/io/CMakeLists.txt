# Where live bytes come from: sockets (this library) as opposed to capture files.
add_library(lrodom_drivers_io STATIC udp_socket_source.cpp lidar_driver_thread.cpp)
target_include_directories(lrodom_drivers_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_drivers_io PUBLIC lrodom_core_common lrodom_drivers_velodyne
                                        Threads::Threads)
lrodom_target_warnings(lrodom_drivers_io)
