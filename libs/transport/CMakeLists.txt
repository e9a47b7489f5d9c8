# rig_transport: LCM channel names and URL rules, safe decoding of every crane_msgs type, and a
# subscriber that survives hostile packets. Depends on lcmtypes and LCM only (no physics).
add_library(rig_transport
  channels.cc
  message_check.cc
  message_walk.cc
  safe_decode.cc
  subscriber.cc
  wire_walk.cc)
target_include_directories(rig_transport PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_transport PUBLIC lcmtypes PkgConfig::LCM)

# Valid samples and the hostile packet corpus, shared by tests/transport and hostile-sender.
# Not for process code.
add_library(rig_transport_testing
  testing/hostile_packets.cc
  testing/sample_messages.cc)
target_link_libraries(rig_transport_testing PUBLIC rig_transport)

# hostile-sender: floods every channel with malformed packets, for tests and drills.
add_subdirectory(tools)
