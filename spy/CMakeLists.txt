# rig-spy-window: the channel spy's window. One decoder: tools/rig_spy.py decodes (the .lcm files
# read at run time, the roster checked); this program starts it with --stream as a child, reads
# its JSON lines without blocking the frame loop and shows them: the channel table and the
# selected channel's last message as a tree of fields with their units. rig_spy_view is the part
# without a window (the command line, the child process, the parsed lines, units from field
# names); spy/window.cc draws with Dear ImGui in the operator console's header-only SDL window
# (console/imgui_sdl_window.h); main.cc is thin.
# Depends on: nlohmann_json; the window on SDL2 and Dear ImGui (stb_image_write for the
# screenshot comes with Debian's imgui); at run time python3 and tools/rig_spy.py.
find_package(SDL2 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(rig_spy_view STATIC spy/options.cc spy/spy_process.cc spy/stream_table.cc spy/units.cc)
target_include_directories(rig_spy_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rig_spy_view PUBLIC nlohmann_json::nlohmann_json)
# The spy of this source tree, unless --spy-script names another.
target_compile_definitions(rig_spy_view PRIVATE RIG_SPY_SCRIPT="${PROJECT_SOURCE_DIR}/tools/rig_spy.py")

add_executable(rig-spy-window main.cc spy/window.cc)
target_include_directories(rig-spy-window PRIVATE ${PROJECT_SOURCE_DIR}/operator-console)
target_link_libraries(rig-spy-window PRIVATE rig_spy_view PkgConfig::IMGUI SDL2::SDL2 ${CMAKE_DL_LIBS})
