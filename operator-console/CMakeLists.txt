# operator-console: one trainee station per crane. rig_console is the library (options, input
# shaping and the gamepad mapping, the command builder, the console model and banners, the
# scripted trainee's ConsolePlanWorld, the LCM loop); rig_console_ui adds the SDL2 window and the
# Dear ImGui panels; main.cc is thin.
# Depends on: rig_transport (LCM, SafeDecode), rig_config (YAML, scenario and plan files; pulls in
# rig_physics for the plan runner), rig_assessment (the precision of the summary's numbers),
# nlohmann_json; the UI on SDL2 and Dear ImGui (Debian
# libimgui-dev ships the SDL2 and OpenGL3 back ends compiled into libimgui.a; its OpenGL3 back
# end loads GL itself, so nothing here links libGL).
find_package(SDL2 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(rig_console STATIC
  console/command_builder.cc
  console/console_app.cc
  console/console_model.cc
  console/console_plan_world.cc
  console/crane_figures.cc
  console/input_mapping.cc
  console/operator_controls.cc
  console/options.cc
  console/virtual_gamepad.cc)
target_include_directories(rig_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rig_console PUBLIC rig_transport rig_config rig_assessment lcmtypes nlohmann_json::nlohmann_json)

add_library(rig_console_ui STATIC
  console/panel_widgets.cc
  console/panels.cc
  console/window_ui.cc)
target_link_libraries(rig_console_ui PUBLIC rig_console PRIVATE PkgConfig::IMGUI SDL2::SDL2 ${CMAKE_DL_LIBS})

add_executable(operator-console main.cc)
target_link_libraries(operator-console PRIVATE rig_console rig_console_ui)
