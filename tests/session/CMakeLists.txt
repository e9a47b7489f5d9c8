# The one input path: queue, snapshots, backtrack determinism on the shipped lift (real ODE).
rig_add_test(session_inputs_test SOURCES inputs_test.cc LIBS rig_session rig_config LABELS instructor)
