# rig-replay: plays a recorded session (an lcm-logger file) back onto LCM for renderers and
# consoles started with --replay: play, pause, speed 0.1-10x, seek by sim time or session time,
# step one message or one world state, loop a range, channel filter; a terminal (commands on
# standard input, a status line) and an SDL2 + Dear ImGui window with the timeline and its
# markers. The engine is libs/replay (rig_replay); rig_replay_app is the command set and the loop
# the terminal and the window share; main.cc is thin. The window reuses the operator console's
# header-only ImGui/SDL window (console/imgui_sdl_window.h).
find_package(SDL2 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(rig_replay_app STATIC replay/commands.cc replay/options.cc replay/replay_loop.cc)
target_include_directories(rig_replay_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rig_replay_app PUBLIC rig_replay)

add_executable(rig-replay main.cc replay/window.cc)
target_include_directories(rig-replay PRIVATE ${PROJECT_SOURCE_DIR}/operator-console)
target_link_libraries(rig-replay PRIVATE rig_replay_app PkgConfig::IMGUI SDL2::SDL2 ${CMAKE_DL_LIBS})
