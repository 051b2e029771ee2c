add_subdirectory(inspect)
add_subdirectory(sim)
add_subdirectory(bench)
add_subdirectory(eval)
