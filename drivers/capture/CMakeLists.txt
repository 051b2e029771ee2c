# Capture files (pcap, pcapng) to UDP payloads: link layer, IP, UDP, IPv4 reassembly; candump
# logs to CAN frames.
add_library(lrodom_drivers_capture STATIC
  capture_stats.cpp
  ip_decoder.cpp
  ipv4_reassembler.cpp
  link_layer.cpp
  pcap_udp_reader.cpp
  candump_line.cpp
  candump_reader.cpp
  candump_stats.cpp
  line_reader.cpp)
target_include_directories(lrodom_drivers_capture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_drivers_capture PUBLIC lrodom_core_common lrodom_drivers_can
                                             PRIVATE PkgConfig::PCAP)
lrodom_target_warnings(lrodom_drivers_capture)
