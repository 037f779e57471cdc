#!/usr/bin/env bash
# Builds the whole tree with AddressSanitizer + UndefinedBehaviorSanitizer (cmake/GraspdSanitizers.cmake)
# and runs the whole CTest suite under them; any report fails the test that caused it.
# With clang-14 (preferred) the build also carries libFuzzer instrumentation (GRASPD_FUZZ), so the
# same build dir serves the fuzz targets in fuzz/. Without clang it falls back to GCC (no fuzzing).
# Usage: scripts/sanitize_test.sh [extra ctest args]
# Env: GRASPD_SANITIZE_BUILD_DIR (default build-sanitize), GRASPD_JOBS (default 2),
#      GRASP_DATA_DIR (test data, default ../shared/data), GRASPD_SANITIZE_FUZZ=0 to skip GRASPD_FUZZ,
#      GRASPD_SANITIZE_STEPS (default "build test"; scripts/test.sh runs "build" beside the
#      container stage, then "test").
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
BUILD="${GRASPD_SANITIZE_BUILD_DIR:-$ROOT/build-sanitize}"
JOBS="${GRASPD_JOBS:-2}"
SUPP="$ROOT/tools/sanitizers"

configure_args=(-DCMAKE_BUILD_TYPE=Release -DGRASPD_BUILD_BENCH=OFF -DGRASPD_SANITIZE=ON)
if [[ -f "$BUILD/CMakeCache.txt" ]]; then
  # Keep the compiler the build dir was configured with (CMake cannot switch it in place).
  grep -q "^CMAKE_CXX_COMPILER:.*clang" "$BUILD/CMakeCache.txt" && is_clang=1 || is_clang=0
elif command -v clang++-14 >/dev/null; then
  export CC=clang-14 CXX=clang++-14
  is_clang=1
else
  is_clang=0
fi
if [[ $is_clang == 1 && "${GRASPD_SANITIZE_FUZZ:-1}" == 1 ]]; then
  configure_args+=(-DGRASPD_FUZZ=ON)
elif [[ $is_clang == 0 ]]; then
  # GCC 12 reports false -Wmaybe-uninitialized under -fsanitize=address; clang keeps -Werror.
  configure_args+=(-DGRASPD_WERROR=OFF)
fi
generator=()
if [[ ! -f "$BUILD/CMakeCache.txt" ]] && command -v ninja >/dev/null; then
  generator=(-G Ninja)
fi

STEPS="${GRASPD_SANITIZE_STEPS:-build test}"
if [[ " $STEPS " == *" build "* ]]; then
  echo "[sanitize] configure $BUILD (${CXX:-cached compiler})"
  cmake -S "$ROOT" -B "$BUILD" "${generator[@]}" "${configure_args[@]}"
  echo "[sanitize] build -j$JOBS"
  cmake --build "$BUILD" -j"$JOBS"
fi
[[ " $STEPS " == *" test "* ]] || exit 0

# halt_on_error / -fno-sanitize-recover: the first report ends the process with a non-zero status.
# alloc_dealloc_mismatch=0: Debian's PCL 1.13 is built as C++14, where PCL_MAKE_ALIGNED_OPERATOR_NEW
# gives its classes an operator new (Eigen's aligned_malloc, i.e. malloc); graspd is C++20, where that
# macro is empty (C++17 aligned new), so a PCL object the library allocates and an inline destructor
# in our code deletes is "malloc vs operator delete" — both end in glibc's free (tools/sanitizers/README.md).
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:alloc_dealloc_mismatch=0"
export LSAN_OPTIONS="suppressions=$SUPP/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$SUPP/ubsan.supp"
export CI="${CI:-true}"
export GRASP_DATA_DIR="${GRASP_DATA_DIR:-$ROOT/../shared/data}"

# Excluded, one reason each (tools/sanitizers/README.md):
#   clang_format_check: reads the sources with clang-format, runs none of graspd's code; the native
#   suite (scripts/test.sh) runs it.
#   memory_after_load_test: checks resident memory after a load; ASan's quarantine keeps freed
#   memory resident on purpose, so the figure means nothing here (the native suite runs it).
exclude='^(clang_format_check|memory_after_load_test)$'
echo "[sanitize] ctest -j$JOBS (excluding: $exclude)"
"$ROOT/scripts/run_ctest.sh" "$BUILD" -j"$JOBS" -E "$exclude" "$@"
