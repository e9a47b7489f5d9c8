# rig_assessment: what an examiner reads off a tandem lift, per trainee and for the pair, and a
# score with its breakdown under weights a training centre sets in a YAML file.
# Also the precision every summary JSON is written to (summary_precision.h: physics-proc's and the
# operator console's summaries).
# Depends on rig_physics (the simulation it watches) and rig_config (strict YAML).
add_library(rig_assessment STATIC assessment.cc summary_precision.cc tailing_curve.cc weights.cc)
target_include_directories(rig_assessment PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(rig_assessment PUBLIC rig_physics rig_config nlohmann_json::nlohmann_json)
