# Readers of the simulator's label files, for the benches and the tests.
add_library(lrodom_sim_labels STATIC csv_table.cpp)
target_include_directories(lrodom_sim_labels PUBLIC ${PROJECT_SOURCE_DIR})
lrodom_target_warnings(lrodom_sim_labels)
