# Transport tests. Unit tests need no network (SafeDecode in process, SafeSubscriber over
# LCM's memq:// provider). The integration tests run real UDP multicast inside private network
# namespaces (tools/netns/) and are skipped (exit 77) where namespaces cannot be made.
rig_add_test(transport_safe_decode_test
  SOURCES safe_decode_test.cc
  LIBS rig_transport_testing)
rig_add_test(transport_raw_lcm_hazard_test
  SOURCES raw_lcm_hazard_test.cc
  LIBS rig_transport_testing)
rig_add_test(transport_subscriber_test
  SOURCES subscriber_test.cc
  LIBS rig_transport_testing)
rig_add_test(transport_channels_test
  SOURCES channels_test.cc
  LIBS rig_transport lcmtypes)
