# operator-console tests: the rig_console library only (no SDL window, no network: the loop test
# uses LCM's in-process memq:// provider).
rig_add_test(operator_console_input_mapping_test
  SOURCES input_mapping_test.cc LIBS rig_console)
rig_add_test(operator_console_command_builder_test
  SOURCES command_builder_test.cc LIBS rig_console)
rig_add_test(operator_console_model_test
  SOURCES console_model_test.cc LIBS rig_console)
rig_add_test(operator_console_plan_world_test
  SOURCES console_plan_world_test.cc LIBS rig_console)
rig_add_test(operator_console_app_test
  SOURCES console_app_test.cc LIBS rig_console)
rig_add_test(operator_console_controls_test
  SOURCES operator_controls_test.cc LIBS rig_console)
rig_add_test(operator_console_nearest_obstacle_test
  SOURCES nearest_obstacle_test.cc LIBS rig_console)
rig_add_test(operator_console_erection_figures_test
  SOURCES erection_figures_test.cc LIBS rig_console)
# A console started without a display and without --headless says so and exits (3) at once.
add_test(NAME operator_console_without_display_exits
  COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER timeout 10 bash -c
    "out=$($<TARGET_FILE:operator-console> --crane main --roster /nonexistent --key /nonexistent 2>&1); rc=$?; echo \"$out\"; [[ $rc == 3 && $out == *'no display'*'--headless'* ]]")
set_tests_properties(operator_console_without_display_exits PROPERTIES LABELS stations)
