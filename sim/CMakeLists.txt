# sim/: the physics benchmark (issue 17). Bullet physics, an Embree depth camera, object sets in the
# layout of ../shared/data/meshes/ycb, the VGN / GIGA grasp-execution and clutter-removal protocol,
# and graspd-sim-bench, which plans through graspd's public API as any client does. sim/ may use
# core/ (meshes, I/O) and client/ (the gRPC client), never server/.
add_subdirectory(render)
add_subdirectory(objects)
add_subdirectory(physics)
add_subdirectory(protocol)
add_subdirectory(bench_tool)
