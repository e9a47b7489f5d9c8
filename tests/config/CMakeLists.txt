# Tests of libs/config.
rig_add_test(config_test SOURCES config_test.cc LIBS rig_config GTest::gmock)
