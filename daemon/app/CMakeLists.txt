# lrodomd itself: the command line, logging, the supervisor.
find_package(spdlog REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_library(lrodom_daemon_app STATIC command_line.cpp logging.cpp counter_log.cpp
                                     trouble_counters.cpp systemd_notifier.cpp
                                     supervisor_status.cpp)
target_include_directories(lrodom_daemon_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_daemon_app PUBLIC lrodom_daemon_runtime spdlog::spdlog
                                               PkgConfig::LIBSYSTEMD)
lrodom_target_warnings(lrodom_daemon_app)

add_executable(lrodomd lrodomd_main.cpp)
target_link_libraries(lrodomd PRIVATE lrodom_daemon_app)
lrodom_target_warnings(lrodomd)
