# The CAN frame type shared by the candump reader, the SocketCAN source and the CAN decoders, and
# the decoder of SocketCAN error frames.
add_library(lrodom_drivers_can STATIC can_error.cpp)
target_include_directories(lrodom_drivers_can PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_drivers_can PUBLIC lrodom_core_common)
lrodom_target_warnings(lrodom_drivers_can)
