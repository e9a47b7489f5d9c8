# instructor-console: the instructor's station (session control, faults, snapshots, lessons over
# signed LCM). A library (action parser, link to physics-proc, lesson scripts) and a thin main.
add_library(instructor_lib STATIC instructor/actions.cc instructor/link.cc instructor/lesson.cc)
target_include_directories(instructor_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(instructor_lib PUBLIC rig_transport rig_config lcmtypes)
add_executable(instructor-console main.cc)
target_link_libraries(instructor-console PRIVATE instructor_lib)
