# rig_config: YAML files -> crane and physics structs. Depends on rig_physics and yaml-cpp.
add_library(rig_config STATIC yaml_reader.cc rig_config.cc scenario_rules.cc)
target_include_directories(rig_config PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_config PUBLIC rig_physics yaml-cpp)
