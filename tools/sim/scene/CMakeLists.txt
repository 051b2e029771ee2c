# The simulator's dynamic scene: moving objects (pedestrians, cars) and smoke plumes, queried at
# an instant. The static world (tools/sim/world) stays immutable; this part holds what changes.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(lrodom_sim_scene STATIC
  moving_object.cpp
  moving_objects.cpp
  moving_objects_snapshot.cpp
  smoke_volume.cpp
  smoke_field.cpp)
target_include_directories(lrodom_sim_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lrodom_sim_scene PUBLIC lrodom_sim_world lrodom_sim_motion Eigen3::Eigen)
lrodom_target_warnings(lrodom_sim_scene)
