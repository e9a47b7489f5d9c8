# Tests of libs/crane: closed-form answers with stated tolerances.
rig_add_test(dh_test SOURCES dh_test.cc LIBS rig_crane)
rig_add_test(axis_control_test SOURCES axis_control_test.cc LIBS rig_crane)
rig_add_test(load_chart_test SOURCES load_chart_test.cc LIBS rig_crane GTest::gmock)
rig_add_test(lmi_test SOURCES lmi_test.cc LIBS rig_crane)
# Fidelity: the boom pose against a construction from the crane's drawing (no DH table).
rig_add_test(boom_geometry_test SOURCES boom_geometry_test.cc LIBS rig_config LABELS fidelity)
rig_add_test(lmi_hysteresis_test SOURCES lmi_hysteresis_test.cc LIBS rig_crane LABELS fidelity)
