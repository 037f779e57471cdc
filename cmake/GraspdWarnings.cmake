# graspd_target_warnings(<target>): strict warnings for graspd's own code only;
# third-party headers come in as SYSTEM includes so they never fail the build.
function(graspd_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wcast-align -Wunused -Woverloaded-virtual
    -Wnull-dereference -Wimplicit-fallthrough)
  if(GRASPD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# graspd_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
function(graspd_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${GRASPD_UNITY_BUILD}
                                           UNITY_BUILD_BATCH_SIZE ${GRASPD_UNITY_BATCH_SIZE})
  target_include_directories(${name} PUBLIC ${GRASPD_ROOT})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  graspd_target_warnings(${name})
endfunction()
