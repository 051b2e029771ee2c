# Xsens MTi over CAN: field decoders and the sample assembler (its times through drivers/clock).
add_library(lrodom_drivers_xsens STATIC
  mti_can_fields.cpp
  imu_sample_assembler.cpp)
target_include_directories(lrodom_drivers_xsens PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_drivers_xsens PUBLIC lrodom_drivers_can lrodom_drivers_clock lrodom_core_common)
lrodom_target_warnings(lrodom_drivers_xsens)
