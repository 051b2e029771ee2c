# lrodom-echo: a DDS subscriber of lrodomd's topics, printing as `ros2 topic echo` does.
add_library(lrodom_echo STATIC echo_yaml.cpp)
target_include_directories(lrodom_echo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_echo PUBLIC lrodom_idl)
lrodom_target_warnings(lrodom_echo)

add_executable(lrodom-echo lrodom_echo_main.cpp)
target_link_libraries(lrodom-echo PRIVATE lrodom_echo lrodom_daemon_dds)
lrodom_target_warnings(lrodom-echo)
