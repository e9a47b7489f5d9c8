# Generates C++ headers for every .lcm file into the build tree, one custom command per file.
find_program(LCM_GEN lcm-gen REQUIRED)
set(LCMTYPES_OUT ${CMAKE_CURRENT_BINARY_DIR}/include)
file(GLOB LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(LCM_HEADERS)
foreach(lcm_file ${LCM_FILES})
  get_filename_component(type_name ${lcm_file} NAME_WE)
  set(header ${LCMTYPES_OUT}/crane_msgs/${type_name}.hpp)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${LCMTYPES_OUT}
    COMMAND ${LCM_GEN} --cpp --cpp-hpath ${LCMTYPES_OUT} ${lcm_file}
    DEPENDS ${lcm_file}
    COMMENT "lcm-gen ${type_name}"
    VERBATIM)
  list(APPEND LCM_HEADERS ${header})
endforeach()
add_custom_target(lcmtypes_gen DEPENDS ${LCM_HEADERS})
add_library(lcmtypes INTERFACE)
add_dependencies(lcmtypes lcmtypes_gen)
target_include_directories(lcmtypes INTERFACE ${LCMTYPES_OUT})
target_link_libraries(lcmtypes INTERFACE PkgConfig::LCM)
