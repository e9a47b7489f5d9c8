# hostile-sender: the hostile packet corpus on the wire (see the header of hostile_sender.cc).
# Run it only inside a private network namespace: tools/netns/run_private.sh hostile-sender ...
add_executable(hostile-sender hostile_sender.cc)
target_link_libraries(hostile-sender PRIVATE rig_transport_testing)
# rig-keys: a session's roster and members' private keys (see the header of rig_keys.cc).
add_executable(rig-keys rig_keys.cc)
target_link_libraries(rig-keys PRIVATE rig_transport rig_yaml)
