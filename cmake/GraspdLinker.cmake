# Links with LLVM's lld when the compiler accepts it (GCC >= 9 and clang do; setup.sh installs lld).
# Why: the test executables link graspd's static libraries against gRPC, protobuf, PCL, VTK and
# OpenCV; GNU ld (bfd) takes 12-14 s for each service test, lld 0.6 s (measured on the same objects,
# bench/RESULTS.md "Build time"). Over the ~220 links of a build and ~300 of the sanitized one
# that is most of a CI run's link time. GRASPD_LINKER=default keeps the toolchain's own linker.
set(GRASPD_LINKER "lld" CACHE STRING "Linker passed as -fuse-ld=<name> (lld, gold, mold, default)")

if(NOT GRASPD_LINKER STREQUAL "default")
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=${GRASPD_LINKER}" GRASPD_HAS_LINKER_${GRASPD_LINKER})
  if(GRASPD_HAS_LINKER_${GRASPD_LINKER})
    add_link_options("-fuse-ld=${GRASPD_LINKER}")
    message(STATUS "graspd: linking with -fuse-ld=${GRASPD_LINKER}")
  else()
    message(STATUS "graspd: -fuse-ld=${GRASPD_LINKER} not usable; the toolchain's default linker")
  endif()
endif()
