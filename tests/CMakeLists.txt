include(GraspdTesting)

# The source root reaches one generated file only (SourceDir()): as a PUBLIC -D it was in every
# test's command line, an absolute path that missed ccache at a new clone path.
configure_file(support/source_dir.cc.in ${CMAKE_CURRENT_BINARY_DIR}/support/source_dir.cc @ONLY)
add_library(graspd_test_support STATIC support/test_data.cc
            ${CMAKE_CURRENT_BINARY_DIR}/support/source_dir.cc)
target_include_directories(graspd_test_support PUBLIC ${GRASPD_ROOT})
target_link_libraries(graspd_test_support PUBLIC GTest::gtest)
graspd_target_warnings(graspd_test_support)
# Every test executable (graspd_test) reuses this target's precompiled header: gtest, gmock, Eigen and
# the standard headers the tests share cost 2-3 s of a test file's ~7 s compile, over ~170 test files
# in each of the two CI builds (bench/RESULTS.md "Build time"). Only header-only, macro-free
# libraries belong here: a test's own -D flags (PCL's, GRASPD_BINARY) must not change what the header
# means, and clang refuses a PCH whose macros differ from the command line's.
# GCC rejects a PCH made with other code-generation flags or predefined macros, so every test is
# compiled like this target: -pthread (gRPC's targets add it; it defines _REENTRANT) and -fPIC
# (PCL's imported targets add it to whatever links them; graspd_test adds it to the rest).
# -fpch-preprocess lets ccache (CMakeLists.txt GRASPD_CCACHE) cache compiles that use the GCC PCH.
target_compile_options(graspd_test_support PUBLIC -pthread $<$<CXX_COMPILER_ID:GNU>:-fpch-preprocess>)
target_link_libraries(graspd_test_support PUBLIC GTest::gmock Eigen3::Eigen)
target_precompile_headers(graspd_test_support PRIVATE
  <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <Eigen/Geometry>
  <algorithm> <atomic> <chrono> <cmath> <cstdint> <cstring> <filesystem> <fstream> <functional>
  <limits> <map> <memory> <mutex> <optional> <random> <set> <sstream> <string> <thread> <vector>)

# Real clouds read with graspd's reader; PCL for oracle tests (PCL by components).
add_library(graspd_test_clouds STATIC support/real_clouds.cc)
target_link_libraries(graspd_test_clouds PUBLIC graspd_test_support graspd_core_io graspd_core_cloud)
graspd_target_warnings(graspd_test_clouds)
find_package(PCL 1.13 REQUIRED COMPONENTS common io search kdtree filters segmentation sample_consensus)
add_library(graspd_pcl_oracle INTERFACE)
target_include_directories(graspd_pcl_oracle SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(graspd_pcl_oracle INTERFACE ${PCL_LIBRARIES})
target_compile_definitions(graspd_pcl_oracle INTERFACE ${PCL_DEFINITIONS})

add_subdirectory(core)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(robot_bridge)
add_subdirectory(sim)
add_subdirectory(deploy)

add_test(NAME clang_format_check COMMAND bash ${GRASPD_ROOT}/scripts/check_format.sh)

# tools/check_layering.py on a tiny CMake project (violations found, a clean project passes).
add_test(NAME check_layering_test COMMAND python3 ${GRASPD_ROOT}/tests/tools/check_layering_test.py)
