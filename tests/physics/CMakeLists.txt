# Tests of libs/physics.
rig_add_test(steel_scene_test SOURCES steel_scene_test.cc LIBS rig_physics)
rig_add_test(quadtree_test SOURCES quadtree_test.cc LIBS rig_physics)
rig_add_test(steel_collision_test SOURCES steel_collision_test.cc LIBS rig_physics)
rig_add_test(suspension_test SOURCES suspension_test.cc LIBS rig_physics)
rig_add_test(tailing_test SOURCES tailing_test.cc LIBS rig_config)
rig_add_test(collision_test SOURCES collision_test.cc LIBS rig_physics)
rig_add_test(lmi_sim_test SOURCES lmi_sim_test.cc LIBS rig_physics)
rig_add_test(tandem_block_test SOURCES tandem_block_test.cc LIBS rig_config LABELS authority)
# Fidelity: the simulation against references that do not read its internal directions.
rig_add_test(tailing_statics_test SOURCES tailing_statics_test.cc LIBS rig_config LABELS fidelity)
rig_add_test(wind_swing_test SOURCES wind_swing_test.cc LIBS rig_physics LABELS fidelity)
rig_add_test(load_pendulum_test SOURCES load_pendulum_test.cc LIBS rig_physics LABELS fidelity)
# The LMI that holds: a 250 t overload in the full simulation, and the scenario's lmi section.
rig_add_test(lmi_overload_test SOURCES lmi_overload_test.cc LIBS rig_config LABELS fidelity)
rig_add_test(lmi_config_test SOURCES lmi_config_test.cc LIBS rig_config GTest::gmock LABELS fidelity)
target_compile_definitions(lmi_config_test PRIVATE RIG_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/lmi_config_test_work")
# The elastic line: static stretch against its drawing, a snatch independent of dt, the
# vibration case of the tail crane's controllers, a free swing's decay under air drag.
rig_add_test(elastic_rope_test SOURCES elastic_rope_test.cc LIBS rig_config LABELS fidelity)
# Clearances: the closed-form distances against sampling, the monitor against each scene's
# drawing and against a brute-force pass over the shipped frame moved beside the lift.
rig_add_test(distance_test SOURCES distance_test.cc LIBS rig_physics LABELS fidelity)
rig_add_test(clearance_test SOURCES clearance_test.cc LIBS rig_config LABELS fidelity)
# Explosions: a vessel started inside its saddles or the ground stops the run as exploded.
rig_add_test(explosion_test SOURCES explosion_test.cc LIBS rig_config LABELS fidelity)
# Faults in the physics (instructor station): each against a number.
rig_add_test(fault_test SOURCES fault_test.cc LIBS rig_physics LABELS instructor)
