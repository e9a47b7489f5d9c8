# rig_yaml: strict YAML reading (MapReader: file:line, key path and range in every error,
# duplicate keys refused). Depends on yaml-cpp and Eigen only, so that libs/transport (the
# session roster) can use it without pulling in the physics.
add_library(rig_yaml STATIC yaml_reader.cc)
target_include_directories(rig_yaml PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_yaml PUBLIC yaml-cpp Eigen3::Eigen)
# rig_config: YAML files -> crane and physics structs, with the cross-field rules of
# scenario_rules.h. Depends on rig_physics and rig_yaml.
add_library(rig_config STATIC rig_config.cc scenario_rules.cc)
target_include_directories(rig_config PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_config PUBLIC rig_physics rig_yaml)
