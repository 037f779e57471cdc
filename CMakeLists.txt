cmake_minimum_required(VERSION 3.22)
# C is required: PCL's config pulls in VTK, whose MPI target needs it.
project(graspd VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(GRASPD_BUILD_TESTS "Build the unit and service tests" ON)
option(GRASPD_BUILD_BENCH "Build the benchmarks" ON)
option(GRASPD_WERROR "Treat warnings in graspd's own code as errors" ON)
# Unity sources: the PCL / OpenCV / gRPC headers are parsed and their templates instantiated once per
# 8 files instead of once per file (library objects 1148 -> 538 CPU s natively; bench/RESULTS.md "Build
# time"). OFF gives one object per file, for quicker rebuilds while editing one file. File-local
# helpers therefore need names that are unique within their library.
option(GRASPD_UNITY_BUILD "Compile each multi-file graspd library as a few unity sources" ON)
set(GRASPD_UNITY_BATCH_SIZE 8 CACHE STRING "Source files per unity source (GRASPD_UNITY_BUILD)")

# A compiler cache outside the build dir (Debian's ccache, in ~/.cache/ccache unless CCACHE_DIR says
# otherwise), so a machine that built this tree before recompiles only what a change touches.
# Paths are hashed relative to the source dir (another clone at the same path hits too) and the shared
# test PCH (tests/CMakeLists.txt) is hashed by content, which ccache only does with that sloppiness.
# OFF, or no ccache installed: plain compiles.
option(GRASPD_CCACHE "Compile through ccache when it is installed" ON)
if(GRASPD_CCACHE)
  find_program(GRASPD_CCACHE_PROGRAM ccache)
  if(GRASPD_CCACHE_PROGRAM)
    set(graspd_ccache_launcher ${CMAKE_COMMAND} -E env
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${GRASPD_CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${graspd_ccache_launcher})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${graspd_ccache_launcher})
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GraspdWarnings)
include(GraspdSanitizers)
include(GraspdLinker)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Everything includes from the repository root: "core/...", "server/...".
set(GRASPD_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(proto)
add_subdirectory(core)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(robot_bridge)
add_subdirectory(sim)
if(GRASPD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASPD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GRASPD_FUZZ)
  add_subdirectory(fuzz)
endif()

# install(): runtime binaries into bin/, example configs into share/graspd/.
include(GraspdInstall)
