# libFuzzer targets, one per parser of outside input (built when GRASPD_FUZZ=ON,
# clang only; scripts/fuzz_test.sh runs each for a bounded time on its corpus in
# fuzz/corpus/<name>/). Every target links the real library that parses the
# input; graspd's code carries -fsanitize=fuzzer-no-link (cmake/GraspdSanitizers.cmake),
# the target itself -fsanitize=fuzzer (libFuzzer's main).

# graspd_fuzzer(<name> DEPS ...): fuzz/<name>_fuzzer.cc → executable <name>_fuzzer.
function(graspd_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_link_libraries(${name}_fuzzer PRIVATE ${ARG_DEPS})
  target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  graspd_target_warnings(${name}_fuzzer)
  set_property(GLOBAL APPEND PROPERTY GRASPD_FUZZERS ${name}_fuzzer)
endfunction()

# Cloud and mesh files, motion capture.
graspd_fuzzer(pcd DEPS graspd_core_io)
graspd_fuzzer(ply DEPS graspd_core_io)
graspd_fuzzer(obj DEPS graspd_core_mesh)
graspd_fuzzer(stl DEPS graspd_core_mesh)
graspd_fuzzer(bvh DEPS graspd_core_mocap)

# Capture files (graspctl capture DIR).
graspd_fuzzer(transforms DEPS graspd_core_capture_files)
graspd_fuzzer(arkit DEPS graspd_core_capture_files)

# The robot bridge's wire protocols, its cell file and the simulators' request parsers.
graspd_fuzzer(rtde DEPS graspd_bridge_rtde)
graspd_fuzzer(primary DEPS graspd_bridge_primary)
graspd_fuzzer(external_control DEPS graspd_bridge_external_control)
graspd_fuzzer(robotiq_reply DEPS graspd_core_common)
graspd_fuzzer(robotiq_sim DEPS graspd_sim_grippers)
graspd_fuzzer(ur_script DEPS graspd_sim_ur_controller)
graspd_fuzzer(cell_config DEPS graspd_bridge_cell)
graspd_fuzzer(pick_job DEPS graspd_bridge_app)

# Image decoding (RGB-D scenes of PlanGrasps, capture depth).
graspd_fuzzer(rgbd DEPS graspd_proto_convert)

# The server's request validation and scene decoding (PlanGrasps), and its --config YAML.
graspd_fuzzer(plan_request DEPS graspd_server_conversion)
graspd_fuzzer(server_config DEPS graspd_server_config)
# Whole client streams (varint-delimited messages): ReconstructCapture, AnalyzeDemonstration.
graspd_fuzzer(capture_request DEPS graspd_server_capture)
graspd_fuzzer(demonstration_request DEPS graspd_server_demonstration)
graspd_fuzzer(track_grasp DEPS graspd_server_lib)
graspd_fuzzer(object_model DEPS graspd_server_lib)
# A bridge's Attach stream into the robot registry.
graspd_fuzzer(attach DEPS graspd_server_lib)

# `fuzzers`: every target above (scripts/fuzz_test.sh builds this one).
get_property(_graspd_fuzzers GLOBAL PROPERTY GRASPD_FUZZERS)
add_custom_target(fuzzers DEPENDS ${_graspd_fuzzers})
