#!/usr/bin/env bash
# Sets everything up and runs every test: Debian packages (scripts/setup.sh),
# a Release build in build/, buf lint on the protos, then CTest (unit tests,
# service tests over a real loopback server, the end-to-end demo check).
# Usage: scripts/test.sh [extra ctest args]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
"$ROOT/scripts/setup.sh"
BUILD="${GRASPD_BUILD_DIR:-$ROOT/build}"
JOBS="${GRASPD_JOBS:-2}"
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD" -j"$JOBS"
echo "[test] buf lint proto/"
"$ROOT/.tools/node_modules/.bin/buf" lint "$ROOT/proto"
echo "[test] ctest"
ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" "$@"
