# physics-proc: the physics authority. A library (headless runner, real-time LCM service, message
# conversion, crane links) and a thin main.
add_library(physics_proc_lib STATIC headless.cc world_messages.cc crane_links.cc journal.cc realtime.cc realtime_inputs.cc resimulate.cc)
target_include_directories(physics_proc_lib PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(physics_proc_lib PUBLIC rig_config rig_physics rig_session rig_assessment rig_transport lcmtypes nlohmann_json::nlohmann_json)
target_link_libraries(physics_proc_lib PRIVATE PkgConfig::SODIUM)  # SHA-256 of session files
add_executable(physics-proc main.cc)
target_link_libraries(physics-proc PRIVATE physics_proc_lib)
