# Tests of libs/config. Edited copies of the shipped files are written under the build tree.
rig_add_test(config_test SOURCES config_test.cc config_rules_test.cc LIBS rig_config GTest::gmock)
target_compile_definitions(config_test PRIVATE RIG_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/config_test_work")
