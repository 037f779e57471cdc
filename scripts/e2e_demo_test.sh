#!/usr/bin/env bash
# End-to-end check of the demo path, run by CTest (e2e_demo_test): starts a real
# graspd on a free loopback port, checks `graspctl health` says SERVING, plans
# on the built-in example scene and on ../shared/data/clouds/gpd/table_mug.pcd,
# checks each JSON answer (>= 1 object, >= 1 grasp, support_plane,
# stage_timings, total_ms) and the --png/--ply files, then sends SIGTERM and
# requires the server to exit 0.
# Usage: scripts/e2e_demo_test.sh BUILD_DIR
#   GRASPD_BIN / GRASPCTL_BIN override the binaries (CTest passes both);
#   GRASP_DATA_DIR overrides the data folder. Under CI=true missing data fails;
#   elsewhere the rest still runs and the script then exits 77, which CTest
#   reports as skipped (SKIP_RETURN_CODE in tests/client/CMakeLists.txt).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:?usage: $0 BUILD_DIR}"
GRASPD="${GRASPD_BIN:-$BUILD/server/graspd}"
GRASPCTL="${GRASPCTL_BIN:-$BUILD/client/graspctl}"
DATA="${GRASP_DATA_DIR:-$ROOT/../shared/data}"
for bin in "$GRASPD" "$GRASPCTL"; do
  [[ -x "$bin" ]] || { echo "FAIL: not built: $bin" >&2; exit 1; }
done

WORK="$(mktemp -d)"
SERVER_PID=""
cleanup() {
  if [[ -n "$SERVER_PID" ]] && kill -0 "$SERVER_PID" 2>/dev/null; then
    kill -KILL "$SERVER_PID" 2>/dev/null || true
  fi
  rm -rf "$WORK"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  echo "--- server log (tail) ---" >&2
  tail -n 40 "$WORK/server.log" >&2 || true
  exit 1
}

PORT="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
ADDR="127.0.0.1:$PORT"
"$GRASPD" --listen-address "$ADDR" >"$WORK/server.log" 2>&1 &
SERVER_PID=$!

for _ in $(seq 1 100); do
  if [[ "$("$GRASPCTL" --server "$ADDR" health 2>/dev/null || true)" == "SERVING" ]]; then break; fi
  kill -0 "$SERVER_PID" 2>/dev/null || fail "graspd exited during start-up"
  sleep 0.2
done
HEALTH="$("$GRASPCTL" --server "$ADDR" health)" || fail "graspctl health exited non-zero"
[[ "$HEALTH" == "SERVING" ]] || fail "health printed '$HEALTH', expected SERVING"
echo "ok: health SERVING on $ADDR"

check_json() {  # file label
  python3 - "$1" "$2" <<'PY' || fail "JSON check failed for $2"
import json, sys
path, label = sys.argv[1], sys.argv[2]
r = json.load(open(path))
problems = []
if len(r.get("objects", [])) < 1: problems.append("no objects")
if len(r.get("grasps", [])) < 1: problems.append("no grasps")
if "support_plane" not in r: problems.append("no support_plane")
if not isinstance(r.get("stage_timings"), list) or not r["stage_timings"]: problems.append("no stage_timings")
if "total_ms" not in r: problems.append("no total_ms")
if problems:
    print(label + ": " + ", ".join(problems), file=sys.stderr); sys.exit(1)
print("ok: %s: %d object(s), %d grasp(s), %.1f ms" % (label, len(r["objects"]), len(r["grasps"]), r["total_ms"]))
PY
}

"$GRASPCTL" --server "$ADDR" plan --example --json --png "$WORK/example.png" --ply "$WORK/example.ply" \
  >"$WORK/example.json" || fail "graspctl plan --example failed"
check_json "$WORK/example.json" "example scene"
[[ "$(head -c 8 "$WORK/example.png" | od -An -tx1 | tr -d ' \n')" == "89504e470d0a1a0a" ]] ||
  fail "--png did not write a PNG"
head -n 1 "$WORK/example.ply" | grep -qx "ply" || fail "--ply did not write a PLY"
echo "ok: example PNG and PLY written"

MUG="$DATA/clouds/gpd/table_mug.pcd"
SKIPPED=""
if [[ -f "$MUG" ]]; then
  "$GRASPCTL" --server "$ADDR" plan --cloud "$MUG" --json >"$WORK/mug.json" ||
    fail "graspctl plan --cloud table_mug.pcd failed"
  check_json "$WORK/mug.json" "table_mug.pcd"
elif [[ "${CI:-}" == "true" ]]; then
  fail "required data file missing (CI=true): $MUG"
else
  echo "skip: $MUG missing (set GRASP_DATA_DIR)"
  SKIPPED="$MUG"
fi

kill -TERM "$SERVER_PID"
set +e
wait "$SERVER_PID"
RC=$?
set -e
SERVER_PID=""
[[ $RC -eq 0 ]] || fail "graspd exited $RC after SIGTERM, expected 0"
echo "ok: graspd exited 0 after SIGTERM"
if [[ -n "$SKIPPED" ]]; then
  echo "SKIP: the rest passed, but $SKIPPED is missing (set GRASP_DATA_DIR)"
  exit 77  # CTest SKIP_RETURN_CODE outside CI
fi
echo "PASS"
