# The Python tools' unit tests, run with Debian's /usr/bin/python3 (as the tools are).
# rig_statics_test.py: the debrief's statics curve (tools/rig_statics.py) against hand-worked
# cases, and how the debrief finds a session's scenario.
add_test(NAME tools_rig_statics_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/rig_statics_test.py)
set_tests_properties(tools_rig_statics_test PROPERTIES TIMEOUT 60 LABELS "evidence")
