#!/usr/bin/env bash
# Sets everything up and runs every test: Debian packages (scripts/setup.sh),
# the layering check (tools/check_layering.py, rules in docs/architecture.md),
# a Release build in build/, buf lint on the protos, CTest (unit tests, service
# tests over a real loopback server, the end-to-end demo checks), then
#   - the container image built from that build and run with podman (scripts/container_test.sh),
#   - the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer in
#     build-sanitize/ (scripts/sanitize_test.sh; clang, which also instruments for libFuzzer),
#   - every libFuzzer target for FUZZ_SECONDS on its committed corpus, from that same build
#     (scripts/fuzz_test.sh),
#   - the concurrency tests of the robot service and the bridge under ThreadSanitizer, only their
#     targets, in build-tsan/ (scripts/tsan_test.sh).
# Usage: scripts/test.sh [extra ctest args for the native suite]
# GRASPD_TEST_STAGES picks stages (default all: "native container sanitize fuzz tsan").
# The sanitized build (a second whole build, clang) runs at low priority (nice 15) beside the container
# stage, which mostly waits on apt and podman; the sanitized suite and the fuzzers run after it. (Not
# beside the native suite: that doubled the suite's 220 s and saved the build about as much.)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
STAGES="${GRASPD_TEST_STAGES:-native container sanitize fuzz tsan}"
"$ROOT/scripts/setup.sh"
# ccache (CMakeLists.txt GRASPD_CCACHE) keeps its objects outside the clone; sized for both builds.
export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-8G}"
command -v ccache >/dev/null && ccache --zero-stats >/dev/null 2>&1 || true
BUILD="${GRASPD_BUILD_DIR:-$ROOT/build}"
JOBS="${GRASPD_JOBS:-2}"
export GRASPD_JOBS="$JOBS"
stage_start=$SECONDS
stage_done() { echo "[test] $1 passed in $((SECONDS - stage_start)) s"; stage_start=$SECONDS; }
has_stage() { [[ " $STAGES " == *" $1 "* ]]; }

if has_stage native || has_stage container; then
  # Ninja for a new build dir: it keeps both cores busy across targets where make's per-directory
  # order idles one (native build of the same tree from scratch on 2 cores: make 23.2 min, Ninja
  # 20.6 min; bench/RESULTS.md "Whole .ci/run from a clean clone").
  generator=()
  [[ -f "$BUILD/CMakeCache.txt" ]] || generator=(-G Ninja)
  # The layering check (tools/check_layering.py) reads what this configure writes: the CMake file
  # API's codemodel (sources per target) and the graphviz graph of the declared links.
  mkdir -p "$BUILD/.cmake/api/v1/query" "$BUILD/layering"
  touch "$BUILD/.cmake/api/v1/query/codemodel-v2"
  printf 'set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)\nset(GRAPHVIZ_GENERATE_DEPENDERS FALSE)\n' \
    >"$BUILD/CMakeGraphVizOptions.cmake"
  cmake -S "$ROOT" -B "$BUILD" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    --graphviz="$BUILD/layering/targets.dot"
  echo "[test] layering check"
  python3 "$ROOT/tools/check_layering.py" "$BUILD"
  cmake --build "$BUILD" -j"$JOBS"
fi
if has_stage native; then
  echo "[test] buf lint proto/"
  "$ROOT/.tools/node_modules/.bin/buf" lint "$ROOT/proto"
  echo "[test] ctest"
  "$ROOT/scripts/run_ctest.sh" "$BUILD" -j"$JOBS" "$@"
  stage_done native
fi
SANITIZE_BUILD="${GRASPD_SANITIZE_BUILD_DIR:-$ROOT/build-sanitize}"
export GRASPD_SANITIZE_BUILD_DIR="$SANITIZE_BUILD"
sanitize_build_pid=""
if has_stage sanitize && has_stage container; then
  echo "[test] sanitized build in the background (log: $SANITIZE_BUILD.log)"
  # Its own process group (setsid), so that a failing stage stops the whole build with it.
  GRASPD_SANITIZE_STEPS=build setsid --wait nice -n 15 "$ROOT/scripts/sanitize_test.sh" \
    >"$SANITIZE_BUILD.log" 2>&1 &
  sanitize_build_pid=$!
  trap '[[ -z "$sanitize_build_pid" ]] || kill -- "-$sanitize_build_pid" 2>/dev/null || true' EXIT
fi
if has_stage container; then
  echo "[test] container"
  "$ROOT/scripts/container_test.sh" "$BUILD"
  stage_done container
fi
if has_stage sanitize; then
  if [[ -n "$sanitize_build_pid" ]]; then
    echo "[test] waiting for the sanitized build"
    if ! wait "$sanitize_build_pid"; then
      tail -n 60 "$SANITIZE_BUILD.log"
      echo "[test] sanitized build failed (log: $SANITIZE_BUILD.log)" >&2
      exit 1
    fi
    sanitize_build_pid=""
    tail -n 2 "$SANITIZE_BUILD.log"
    stage_done "sanitized build (beside the container stage)"
  else
    GRASPD_SANITIZE_STEPS=build "$ROOT/scripts/sanitize_test.sh"
  fi
  # CTest starts the costliest tests first when it has their past times; the native suite's, just
  # measured, rank the same tests well enough that the two cores do not idle behind a late long one.
  native_costs="$BUILD/Testing/Temporary/CTestCostData.txt"
  if [[ -f "$native_costs" && ! -f "$SANITIZE_BUILD/Testing/Temporary/CTestCostData.txt" ]]; then
    mkdir -p "$SANITIZE_BUILD/Testing/Temporary"
    cp "$native_costs" "$SANITIZE_BUILD/Testing/Temporary/"
  fi
  echo "[test] sanitizers"
  GRASPD_SANITIZE_STEPS=test "$ROOT/scripts/sanitize_test.sh"
  stage_done sanitize
fi
if has_stage fuzz; then
  echo "[test] fuzz"
  GRASPD_FUZZ_BUILD_DIR="$SANITIZE_BUILD" JOBS="$JOBS" FUZZ_SECONDS="${FUZZ_SECONDS:-10}" \
    "$ROOT/scripts/fuzz_test.sh"
  stage_done fuzz
fi
if has_stage tsan; then
  echo "[test] tsan"
  GRASPD_TSAN_BUILD_DIR="${GRASPD_TSAN_BUILD_DIR:-$ROOT/build-tsan}" "$ROOT/scripts/tsan_test.sh"
  stage_done tsan
fi
command -v ccache >/dev/null && ccache --show-stats 2>/dev/null | grep -E "Hits|Misses|Cache size" || true
echo "[test] all stages passed: $STAGES"
