# instructor-console: the instructor's station (session control, faults, snapshots, lessons over
# signed LCM). instructor_lib is the library (action parser, link to physics-proc, lesson scripts,
# the session view the window draws from); instructor_ui adds the SDL2 window and the Dear ImGui
# panels (the crane figures come from the operator console's library); main.cc is thin.
find_package(SDL2 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(instructor_lib STATIC instructor/actions.cc instructor/link.cc instructor/lesson.cc instructor/session_view.cc)
target_include_directories(instructor_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(instructor_lib PUBLIC rig_transport rig_config lcmtypes)

add_library(instructor_ui STATIC instructor/panels.cc instructor/window.cc)
target_link_libraries(instructor_ui PUBLIC instructor_lib rig_console PRIVATE PkgConfig::IMGUI SDL2::SDL2 ${CMAKE_DL_LIBS})

add_executable(instructor-console main.cc)
target_link_libraries(instructor-console PRIVATE instructor_lib instructor_ui)
