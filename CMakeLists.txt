cmake_minimum_required(VERSION 3.25)
project(lrodom VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(LRODOM_WERROR "Treat compiler warnings as errors (CI sets this)" OFF)
set(LRODOM_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")
option(LRODOM_FUZZ "Build the libFuzzer targets (needs clang); builds only libraries and fuzzers" OFF)
option(LRODOM_BENCH "Build the Google Benchmark binaries" ON)
option(LRODOM_TESTS "Build the unit and integration tests" ON)

include(cmake/LrodomWarnings.cmake)
include(cmake/LrodomSanitizers.cmake)

find_package(PkgConfig REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(drivers)
# The fuzz build's targets need no DDS.
if(NOT LRODOM_FUZZ)
  add_subdirectory(idl)
endif()
add_subdirectory(daemon)
# The fuzz build needs only the libraries its targets link.
if(NOT LRODOM_FUZZ)
  add_subdirectory(tools)
endif()

# cmake --install: the daemon and the echo tool, the systemd unit (configured with the install
# paths), the documented configuration and the Cyclone DDS XML it names.
if(NOT LRODOM_FUZZ)
  include(GNUInstallDirs)
  set(LRODOMD_INSTALL_PATH ${CMAKE_INSTALL_FULL_BINDIR}/lrodomd)
  set(LRODOM_CONFIG_INSTALL_DIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/lrodom)
  configure_file(systemd/lrodomd.service.in ${PROJECT_BINARY_DIR}/systemd/lrodomd.service @ONLY)
  install(TARGETS lrodomd lrodom-echo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${PROJECT_BINARY_DIR}/systemd/lrodomd.service
          DESTINATION lib/systemd/system)
  install(FILES config/lrodomd.yaml config/cyclonedds.xml
          DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/lrodom)
endif()

if(LRODOM_FUZZ)
  add_subdirectory(test/fuzz)
elseif(LRODOM_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
