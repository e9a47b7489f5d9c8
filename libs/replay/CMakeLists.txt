# rig_replay: rig-replay's engine, without any window or network: the index of a recorded
# session (world states by sim time, the events worth a timeline marker), the playhead (play,
# pause, speed, seek, loop on the log's own timestamps) and the player that hands the recorded
# packets out in order through LCM's eventlog API. Depends on rig_transport (SafeDecode of the
# envelopes and messages it indexes) and LCM.
add_library(rig_replay STATIC log_index.cc playhead.cc player.cc)
target_include_directories(rig_replay PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_replay PUBLIC rig_transport PkgConfig::LCM)
