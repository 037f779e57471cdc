# Sanitizer and fuzzing flags for graspd's own code (included from the top CMakeLists.txt before
# any target is defined, so they reach every target this project compiles and links; the third-party
# libraries are prebuilt Debian packages and stay uninstrumented).
#
# GRASPD_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer; any UB report aborts the process
#   (-fno-sanitize-recover) so a CTest fails instead of printing and passing. -O1 keeps ASan fast
#   enough for the whole suite; light debug info gives file:line in the stack traces.
# GRASPD_FUZZ=ON (clang only, implies GRASPD_SANITIZE): also -fsanitize=fuzzer-no-link, the coverage
#   instrumentation libFuzzer needs, so fuzz targets (fuzz/, linked with -fsanitize=fuzzer) can live
#   in the same sanitized build as the test suite.
# Run-time options and suppressions: scripts/sanitize_test.sh, tools/sanitizers/.
option(GRASPD_SANITIZE "Build graspd with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASPD_FUZZ "Add libFuzzer coverage instrumentation (clang); implies GRASPD_SANITIZE" OFF)

if(GRASPD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRASPD_FUZZ needs clang (e.g. CC=clang-14 CXX=clang++-14), not "
                        "${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(GRASPD_SANITIZE ON CACHE BOOL "" FORCE)
endif()

if(GRASPD_SANITIZE)
  set(_graspd_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined
                             -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(_graspd_debug_info -gline-tables-only)
  else()
    set(_graspd_debug_info -g1)
  endif()
  # Appended after CMAKE_CXX_FLAGS_<CONFIG>, so -O1 wins over the build type's -O2 / -O3.
  add_compile_options(${_graspd_sanitize_flags} ${_graspd_debug_info} -O1)
  add_link_options(${_graspd_sanitize_flags})
  # Eigen turns its plain-malloc allocator into a "handmade" aligned one when it sees
  # __SANITIZE_ADDRESS__ (GCC defines it); then Eigen buffers allocated inside the prebuilt PCL
  # (plain malloc) and freed in graspd's code, or the reverse, are reported as bad frees. Keep the
  # allocator the prebuilt libraries use: glibc malloc is 16-byte aligned on x86-64, which is all
  # Eigen asks for without -mavx (graspd builds without -march flags).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  list(JOIN _graspd_sanitize_flags " " _graspd_shown)
  message(STATUS "graspd: sanitizers on (${_graspd_shown})")
endif()

if(GRASPD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
  message(STATUS "graspd: libFuzzer coverage instrumentation on (-fsanitize=fuzzer-no-link)")
endif()

# GRASPD_TSAN=ON (clang): ThreadSanitizer instead of ASan/UBSan (they cannot be combined), for the
# concurrency tests of the robot service and the bridge (scripts/tsan_test.sh builds only those).
# Debian's gRPC and protobuf are not instrumented: tools/sanitizers/tsan.supp says what that means.
option(GRASPD_TSAN "Build graspd with ThreadSanitizer (clang; not with GRASPD_SANITIZE)" OFF)
if(GRASPD_TSAN)
  if(GRASPD_SANITIZE)
    message(FATAL_ERROR "GRASPD_TSAN and GRASPD_SANITIZE (ASan) cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -gline-tables-only -O1)
  add_link_options(-fsanitize=thread)
  message(STATUS "graspd: ThreadSanitizer on")
endif()
