# physics-proc as a program: error messages, exit codes, summary and repeatability.
add_test(NAME physics_proc_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:physics-proc> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
set_tests_properties(physics_proc_cli PROPERTIES TIMEOUT 300)
