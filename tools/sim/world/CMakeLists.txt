# The simulator's static world: analytic primitives, their materials and ray casting over a BVH.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(lrodom_sim_world STATIC bvh.cpp height_field.cpp shapes.cpp world.cpp)
target_include_directories(lrodom_sim_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_sim_world PUBLIC Eigen3::Eigen)
lrodom_target_warnings(lrodom_sim_world)
