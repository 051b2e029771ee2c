add_executable(lrodom-inspect
  main.cpp
  inspect_pcap.cpp
  progress.cpp
  summary.cpp)
target_link_libraries(lrodom-inspect PRIVATE lrodom_drivers_capture lrodom_drivers_velodyne)
lrodom_target_warnings(lrodom-inspect)
