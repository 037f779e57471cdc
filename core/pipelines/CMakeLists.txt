# The five pipelines (docs/architecture.md): each folder one library whose one
# header holds the pipeline's Config, Request, Result and entry points; the
# server's reactors and sessions call only these.
add_subdirectory(tabletop)
add_subdirectory(detection)
add_subdirectory(generative)
add_subdirectory(capture)
add_subdirectory(demonstration)
