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
# Signed envelopes, the roster and key files (libsodium for the hand-built forgeries).
rig_add_test(transport_envelope_test
  SOURCES envelope_test.cc
  LIBS rig_transport rig_yaml PkgConfig::SODIUM
  LABELS authority)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work)
target_compile_definitions(transport_envelope_test PRIVATE RIG_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")

# Receiving process of the integration tests (not a GoogleTest binary).
add_executable(transport-storm-receiver storm_receiver.cc)
target_link_libraries(transport-storm-receiver PRIVATE rig_transport)

add_test(NAME transport_storm_integration
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport_storm_test.sh
          $<TARGET_FILE:hostile-sender> $<TARGET_FILE:transport-storm-receiver>
          ${PROJECT_SOURCE_DIR}/tools/netns/run_private.sh)
set_tests_properties(transport_storm_integration PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 30)

add_test(NAME transport_lan_multicast
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lan_multicast_test.sh
          ${PROJECT_SOURCE_DIR}/tools/netns/lan.sh ${PROJECT_SOURCE_DIR}/tools/netns/mcast_probe.py
          $<TARGET_FILE:hostile-sender> $<TARGET_FILE:transport-storm-receiver>)
set_tests_properties(transport_lan_multicast PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 40)

# libFuzzer target for SafeDecode (see the header of fuzz_safe_decode.cc for how to run it).
# Compiles the decoding sources itself so that they carry the fuzzer's coverage instrumentation.
option(RIG_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(RIG_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(transport_src ${PROJECT_SOURCE_DIR}/libs/transport)
    add_executable(fuzz_safe_decode
      fuzz_safe_decode.cc
      ${transport_src}/message_check.cc
      ${transport_src}/message_walk.cc
      ${transport_src}/safe_decode.cc
      ${transport_src}/wire_walk.cc
      ${transport_src}/testing/sample_messages.cc)
    target_include_directories(fuzz_safe_decode PRIVATE ${PROJECT_SOURCE_DIR}/libs)
    target_link_libraries(fuzz_safe_decode PRIVATE lcmtypes)
    target_compile_options(fuzz_safe_decode PRIVATE
      -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(fuzz_safe_decode PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    message(WARNING "RIG_FUZZ needs clang (libFuzzer); ${CMAKE_CXX_COMPILER_ID} found: no fuzz targets")
  endif()
endif()
