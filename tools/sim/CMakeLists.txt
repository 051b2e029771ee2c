# lrodom-sim's parts (issue 4, in progress): wire-format writers, vehicle motion and IMU, the
# static world with ray casting. Each part is a library of its own.
add_subdirectory(wire)
add_subdirectory(motion)
add_subdirectory(world)
add_subdirectory(lidar)
add_subdirectory(scene)
add_subdirectory(radar)
