add_subdirectory(wire)
add_subdirectory(motion)
add_subdirectory(world)
