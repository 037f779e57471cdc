# Tests of core/pipelines, one folder per pipeline.
add_subdirectory(tabletop)
add_subdirectory(detection)
add_subdirectory(capture)
add_subdirectory(demonstration)
