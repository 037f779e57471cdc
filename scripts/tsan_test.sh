#!/usr/bin/env bash
# Builds only the concurrency tests of the robot service (tests/server/robot/) and of the bridge
# (tests/robot_bridge/bridge/: its session races and the whole cell end to end) with ThreadSanitizer
# (clang-14, -DGRASPD_TSAN=ON, cmake/GraspdSanitizers.cmake) in its own build dir, and runs them;
# any report fails the test that caused it (halt_on_error). Suppressions: tools/sanitizers/tsan.supp
# (third-party libraries only).
# Usage: scripts/tsan_test.sh [extra ctest args]
# Env: GRASPD_TSAN_BUILD_DIR (default build-tsan), GRASPD_JOBS (default 2), GRASP_DATA_DIR.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
BUILD="${GRASPD_TSAN_BUILD_DIR:-$ROOT/build-tsan}"
JOBS="${GRASPD_JOBS:-2}"
TARGETS=(robot_service_test robot_job_send_race_test robot_emergency_stop_test
         robot_attach_announce_test bridge_session_test bridge_pick_e2e_test)
# Their gtest suites (gtest_discover_tests names tests Suite.Name).
SUITES='^(RobotServiceTest|JobSendRaceTest|EmergencyStopTest|AttachAnnounceTest|BridgeSessionTest|PickEndToEndTest)\.'

if [[ ! -f "$BUILD/CMakeCache.txt" ]]; then
  export CC=clang-14 CXX=clang++-14
  generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  echo "[tsan] configure $BUILD"
  cmake -S "$ROOT" -B "$BUILD" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DGRASPD_BUILD_BENCH=OFF -DGRASPD_TSAN=ON
fi
start=$SECONDS
echo "[tsan] build ${TARGETS[*]} -j$JOBS"
cmake --build "$BUILD" -j"$JOBS" --target "${TARGETS[@]}"
echo "[tsan] built in $((SECONDS - start)) s"

# halt_on_error: the first report ends the test process with exit code 66.
export TSAN_OPTIONS="halt_on_error=1:exitcode=66:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$ROOT/tools/sanitizers/tsan.supp:print_suppressions=0"
export CI="${CI:-true}"
export GRASP_DATA_DIR="${GRASP_DATA_DIR:-$ROOT/../shared/data}"
start=$SECONDS
"$ROOT/scripts/run_ctest.sh" "$BUILD" -j"$JOBS" -R "$SUITES" "$@"
echo "[tsan] tests ran in $((SECONDS - start)) s"
