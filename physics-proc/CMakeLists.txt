# physics-proc: headless plan runner now; the real-time LCM service wires the same library.
add_library(physics_proc_lib STATIC headless.cc)
target_include_directories(physics_proc_lib PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(physics_proc_lib PUBLIC rig_config rig_physics nlohmann_json::nlohmann_json)
add_executable(physics-proc main.cc)
target_link_libraries(physics-proc PRIVATE physics_proc_lib)
