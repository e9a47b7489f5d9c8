# rig_physics: ODE suspension model, steel scene, broad phase, simulation state, plans.
# Depends on rig_crane, Eigen and ODE; no LCM.
add_library(rig_physics STATIC
  steel_scene.cc
  quadtree.cc
  steel_collision.cc
  geom_tag.cc
  ode_world.cc
  contact.cc
  rope.cc
  distance.cc
  clearance.cc
  faults.cc
  suspension.cc
  simulation.cc
  plan.cc
  plan_world.cc)
target_include_directories(rig_physics PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_physics PUBLIC rig_crane Eigen3::Eigen PkgConfig::ODE)
