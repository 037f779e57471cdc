# core/: algorithms on plain structs. No gRPC, no protobuf. One library per unit
# folder, each linking only what it uses.
add_subdirectory(common)
add_subdirectory(io)
add_subdirectory(segmentation)
add_subdirectory(grasp)
add_subdirectory(planning)
add_subdirectory(scene)
add_subdirectory(mesh)
add_subdirectory(demonstration)
add_subdirectory(markers)
add_subdirectory(mocap)
