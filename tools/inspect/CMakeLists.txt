# The reports live in a library so tests can run them on files they write.
add_library(lrodom_inspect STATIC
  inspect_pcap.cpp
  inspect_candump.cpp
  progress.cpp
  summary.cpp)
target_link_libraries(lrodom_inspect PUBLIC lrodom_drivers_capture lrodom_drivers_velodyne
                                            lrodom_drivers_io)
lrodom_target_warnings(lrodom_inspect)

add_executable(lrodom-inspect main.cpp)
target_link_libraries(lrodom-inspect PRIVATE lrodom_inspect)
lrodom_target_warnings(lrodom-inspect)
