# smartmicro UMRR / DRVEGRD 4D radar: target-list frame decoders and the cycle assembler.
add_library(lrodom_drivers_smartmicro STATIC
  target_list_decoder.cpp
  target_point.cpp
  radar_cycle_assembler.cpp)
target_link_libraries(lrodom_drivers_smartmicro PUBLIC lrodom_drivers_can lrodom_core_common)
lrodom_target_warnings(lrodom_drivers_smartmicro)
