# rig_session: the one way in for every input that changes the world (operator drives, rigging,
# faults, snapshots, backtracks), stamped with the step it takes effect, and the snapshot ring.
# Depends on rig_physics; no LCM (the adapters to the wire live in physics-proc).
add_library(rig_session STATIC inputs.cc snapshots.cc input_applier.cc)
target_include_directories(rig_session PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_session PUBLIC rig_physics)
