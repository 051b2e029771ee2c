# lrodom-sim's parts (issue 4, in progress): wire-format writers, vehicle motion and IMU, the
# static world with ray casting. Each part is a library of its own.
add_subdirectory(wire)
add_subdirectory(motion)
add_subdirectory(world)
add_subdirectory(lidar)
add_subdirectory(scene)
add_subdirectory(radar)
add_subdirectory(runner)

add_executable(lrodom-sim lrodom_sim_main.cpp)
target_link_libraries(lrodom-sim PRIVATE lrodom_sim_runner lrodom_sim_scenario)
lrodom_target_warnings(lrodom-sim)
add_subdirectory(scenario)
