# rig_transport: LCM channel names and URL rules, safe decoding of every crane_msgs type, the
# session roster, signed envelopes (libsodium), and a subscriber that survives hostile packets
# and hands no handler an unverified message. Depends on lcmtypes, LCM, libsodium and rig_yaml
# (the roster file); no physics.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET GLOBAL libsodium)
add_library(rig_transport
  channels.cc
  envelope.cc
  keys.cc
  message_check.cc
  message_walk.cc
  publisher.cc
  roster.cc
  safe_decode.cc
  subscriber.cc
  wire_walk.cc)
target_include_directories(rig_transport PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_transport PUBLIC lcmtypes PkgConfig::LCM PRIVATE PkgConfig::SODIUM rig_yaml)

# Valid samples and the hostile packet corpus, shared by tests/transport and hostile-sender.
# Not for process code.
add_library(rig_transport_testing
  testing/hostile_packets.cc
  testing/sample_messages.cc)
target_link_libraries(rig_transport_testing PUBLIC rig_transport)

# hostile-sender: floods every channel with malformed packets, for tests and drills.
add_subdirectory(tools)
