# libFuzzer targets, one per parser. tools/test.sh runs each for a bounded time from the seeds in
# test/fuzz/corpus/<target>/.
function(lrodom_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  lrodom_target_warnings(${name})
endfunction()

foreach(area capture candump smartmicro xsens)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
endforeach()
lrodom_add_fuzzer(fuzz_velodyne_packets fuzz_velodyne_packets.cpp lrodom_drivers_velodyne)
