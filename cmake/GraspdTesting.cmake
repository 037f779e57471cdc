find_package(GTest REQUIRED)
include(GoogleTest)

# graspd_test(<name> SOURCES ... DEPS ...): one test executable registered with
# CTest through gtest_discover_tests (each TEST is its own CTest case).
function(graspd_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE graspd_test_support ${ARG_DEPS} GTest::gtest GTest::gmock
                        GTest::gtest_main)
  graspd_target_warnings(${name})
  # The precompiled header of graspd_test_support (tests/CMakeLists.txt), which is -fPIC.
  target_compile_options(${name} PRIVATE ${CMAKE_CXX_COMPILE_OPTIONS_PIC})
  target_precompile_headers(${name} REUSE_FROM graspd_test_support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
