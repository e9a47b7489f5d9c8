add_subdirectory(crane)
add_subdirectory(physics)
add_subdirectory(config)
add_subdirectory(transport)
