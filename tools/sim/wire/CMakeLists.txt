# Writers of the simulator's wire formats: pcap with Ethernet/IPv4/UDP frames, VLP-16 packets,
# candump logs, CAN bus timing, smartmicro and Xsens frames. Written from the protocol specs, not
# from lrodom's decoders, so that the tests can set one against the other.
add_library(lrodom_sim_wire STATIC
  pcap_writer.cpp
  vlp16_encoder.cpp
  candump_writer.cpp
  can_bus_clock.cpp
  smartmicro_encoder.cpp
  xsens_encoder.cpp)
target_include_directories(lrodom_sim_wire PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_sim_wire PUBLIC lrodom_drivers_can lrodom_core_common)
lrodom_target_warnings(lrodom_sim_wire)
