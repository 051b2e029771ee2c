# lrodom-sim: wire-format writers, vehicle motion and IMU, the static world with ray casting, the
# sensor models, the dynamic scene, scenarios, the runner and the label readers, each a library
# of its own, and the command.
add_subdirectory(wire)
add_subdirectory(motion)
add_subdirectory(world)
add_subdirectory(lidar)
add_subdirectory(scene)
add_subdirectory(radar)
add_subdirectory(runner)
add_subdirectory(labels)

add_executable(lrodom-sim lrodom_sim_main.cpp)
target_link_libraries(lrodom-sim PRIVATE lrodom_sim_runner lrodom_sim_scenario)
lrodom_target_warnings(lrodom-sim)
add_subdirectory(scenario)
