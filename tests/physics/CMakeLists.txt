# Tests of libs/physics.
rig_add_test(steel_scene_test SOURCES steel_scene_test.cc LIBS rig_physics)
rig_add_test(quadtree_test SOURCES quadtree_test.cc LIBS rig_physics)
rig_add_test(steel_collision_test SOURCES steel_collision_test.cc LIBS rig_physics)
