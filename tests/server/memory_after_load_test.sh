#!/usr/bin/env bash
# Memory after load (issue 9), run by CTest: a real graspd (2 workers) on a free
# loopback port, one warm-up plan, then `graspctl bench` with 8 clients for 4 s
# planning on the 640x480 stereo cloud while it samples the server's VmRSS;
# passes when every call was OK and the resident memory once idle again is
# within 10 % of the level before the load (the idle trim, server/main.cc's
# single malloc arena). Not run under AddressSanitizer: its quarantine holds
# freed memory on purpose.
# Usage: tests/server/memory_after_load_test.sh GRASPD GRASPCTL
#   GRASP_DATA_DIR overrides the data folder; under CI=true missing data fails.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
GRASPD="${1:?usage: $0 GRASPD GRASPCTL}"
GRASPCTL="${2:?usage: $0 GRASPD GRASPCTL}"
DATA="${GRASP_DATA_DIR:-$ROOT/../shared/data}"
CLOUD="$DATA/clouds/pcl/table_scene_mug_stereo_textured.pcd"
if [[ ! -f "$CLOUD" ]]; then
  echo "missing $CLOUD (set GRASP_DATA_DIR)" >&2
  [[ "${CI:-}" == true ]] && exit 1
  exit 77  # CTest SKIP_RETURN_CODE outside CI
fi

WORK="$(mktemp -d)"
PID=""
cleanup() {
  [[ -n "$PID" ]] && kill -KILL "$PID" 2>/dev/null || true
  rm -rf "$WORK"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  tail -n 20 "$WORK/graspd.log" >&2 || true
  exit 1
}

"$GRASPD" --listen-address 127.0.0.1:0 --worker-threads 2 --log-level warn \
  >"$WORK/graspd.out" 2>"$WORK/graspd.log" &
PID=$!
PORT=""
for _ in $(seq 1 100); do
  PORT="$(sed -n 's/^graspd listening on port \([0-9]*\)$/\1/p' "$WORK/graspd.out")"
  [[ -n "$PORT" ]] && break
  kill -0 "$PID" 2>/dev/null || fail "graspd exited during start-up"
  sleep 0.1
done
[[ -n "$PORT" ]] || fail "graspd printed no port"
ADDR="127.0.0.1:$PORT"
"$GRASPCTL" --server "$ADDR" plan --cloud "$CLOUD" >/dev/null || fail "warm-up plan failed"
sleep 2  # the idle trim after the warm-up, so "before" is the idle level
"$GRASPCTL" --server "$ADDR" bench --cloud "$CLOUD" --clients 8 --duration-s 4 \
  --deadline-ms 60000 --server-pid "$PID" --memory-before-s 1 --memory-after-s 4 \
  --json >"$WORK/bench.json" || fail "graspctl bench failed"
python3 - "$WORK/bench.json" <<'PY' || fail "memory or codes check failed"
import json, sys
r = json.load(open(sys.argv[1]))
m, k = r["memory_kib"], r["kinds"].get("plan", r)
print("RSS before %.1f MiB, peak %.1f MiB, after %.1f MiB (%.1f %%); %d calls, codes %s" % (
    m["before"] / 1024, m["peak"] / 1024, m["after"] / 1024, 100.0 * m["after"] / m["before"],
    k["calls"], k["status_counts"]))
ok = True
if set(k["status_counts"]) != {"OK"}:
    print("calls other than OK"); ok = False
if k["calls"] < 8:
    print("fewer than 8 calls: the load did not run"); ok = False
if m["peak"] <= m["before"]:
    print("the peak is not above the level before: nothing was measured"); ok = False
if m["after"] > 1.10 * m["before"]:
    print("memory after the load is more than 10 % above its level before"); ok = False
sys.exit(0 if ok else 1)
PY
kill -TERM "$PID"
wait "$PID" || fail "graspd did not exit 0 on SIGTERM"
PID=""
echo "ok"
