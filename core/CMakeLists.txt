add_subdirectory(common)
add_subdirectory(radar)
add_subdirectory(fusion)
add_subdirectory(lio)
