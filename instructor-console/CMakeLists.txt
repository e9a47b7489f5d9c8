# instructor-console: the instructor's station (session control and e-stops over signed LCM).
# Depends on rig_transport (roster, keys, signed publishing) and lcmtypes.
add_executable(instructor-console main.cc)
target_link_libraries(instructor-console PRIVATE rig_transport lcmtypes)
