# physics-proc as a program: error messages, exit codes, summary and repeatability.
add_test(NAME physics_proc_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:physics-proc> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
set_tests_properties(physics_proc_cli PROPERTIES TIMEOUT 900)
rig_add_test(crane_links_test SOURCES crane_links_test.cc LIBS physics_proc_lib LABELS authority)
rig_add_test(world_messages_test SOURCES world_messages_test.cc LIBS physics_proc_lib)
# The precision of the summaries' numbers (assessment/summary_precision.h) and a written summary.
rig_add_test(summary_precision_test SOURCES summary_precision_test.cc LIBS physics_proc_lib)
