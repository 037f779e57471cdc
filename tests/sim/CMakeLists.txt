add_subdirectory(render)
add_subdirectory(objects)
add_subdirectory(physics)
add_subdirectory(protocol)
