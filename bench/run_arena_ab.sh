#!/usr/bin/env bash
# A/B of glibc's malloc arenas in graspd (issue 9, bench/RESULTS.md "Memory after load"):
# for each client count and repetition, alternately a graspd with glibc's default arenas
# (MALLOC_ARENA_MAX=16, what glibc picks on 2 cores) and with one (MALLOC_ARENA_MAX=1, what
# graspd sets itself): one warm-up plan, `graspctl bench` for DURATION s on the 640x480 stereo
# cloud, then VmRSS once idle. Prints one line per run: calls/s, p50, RSS before/after.
# Usage: bench/run_arena_ab.sh [graspd] [graspctl] [duration-s] [repetitions]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
GRASPD="${1:-$ROOT/build/server/graspd}"
GRASPCTL="${2:-$ROOT/build/client/graspctl}"
DURATION="${3:-5}"
REPS="${4:-3}"
CLOUD="${GRASP_DATA_DIR:-$ROOT/../shared/data}/clouds/pcl/table_scene_mug_stereo_textured.pcd"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
run() {  # arenas clients
  MALLOC_ARENA_MAX="$1" "$GRASPD" --listen-address 127.0.0.1:0 --worker-threads 2 \
    --log-level warn >"$WORK/out" 2>/dev/null &
  local pid=$! port=""
  for _ in $(seq 1 100); do
    port="$(sed -n 's/^graspd listening on port \([0-9]*\)$/\1/p' "$WORK/out")"
    [[ -n "$port" ]] && break
    sleep 0.1
  done
  "$GRASPCTL" --server "127.0.0.1:$port" plan --cloud "$CLOUD" >/dev/null
  sleep 2
  "$GRASPCTL" --server "127.0.0.1:$port" bench --cloud "$CLOUD" --clients "$2" \
    --duration-s "$DURATION" --deadline-ms 60000 --server-pid "$pid" --memory-before-s 1 \
    --memory-after-s 6 --json >"$WORK/bench.json"
  kill -TERM "$pid"
  wait "$pid" || true
  python3 - "$WORK/bench.json" "$1" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
k, m = r["kinds"].get("plan", r), r["memory_kib"]
print("clients=%d arenas=%-2s calls/s %.1f  p50 %.1f ms  RSS %.1f -> %.1f MiB (%.1f %%)  codes %s" % (
    r["clients"], sys.argv[2], k["throughput_per_s"], k["latency_ms"]["p50"], m["before"] / 1024,
    m["after"] / 1024, 100.0 * m["after"] / m["before"], k["status_counts"]))
PY
}
for clients in 1 8; do
  for _ in $(seq 1 "$REPS"); do
    run 16 "$clients"
    run 1 "$clients"
  done
done
