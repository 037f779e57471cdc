#!/usr/bin/env bash
# End-to-end PlanGrasps through gRPC on loopback: a 640x480 cloud sent as a
# PackedPointCloud (4.9 MB per call, transfer included), 1/2/4/8 concurrent
# clients, each on its own channel, DURATION seconds each. Server and load
# generator share this machine's cores.
# Usage: bench/run_grpc_bench.sh [build-dir] [duration-s]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
DURATION="${2:-10}"
DATA="${GRASP_DATA_DIR:-$ROOT/../shared/data}"
CLOUD="$DATA/clouds/pcl/table_scene_mug_stereo_textured.pcd"
cmake --build "$BUILD" -j2 --target graspd graspctl >/dev/null
PORT="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
"$BUILD/server/graspd" --listen-address "127.0.0.1:$PORT" --log-level warn >/tmp/graspd_bench.log 2>&1 &
PID=$!
trap 'kill -TERM $PID 2>/dev/null || true; wait $PID 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
  [[ "$("$BUILD/client/graspctl" --server "127.0.0.1:$PORT" health 2>/dev/null || true)" == SERVING ]] && break
  sleep 0.1
done
echo "| clients | calls | calls/s | p50 ms | p90 ms | p99 ms | codes |"
echo "|---|---|---|---|---|---|---|"
for n in 1 2 4 8; do
  "$BUILD/client/graspctl" --server "127.0.0.1:$PORT" bench --cloud "$CLOUD" --packed \
    --clients "$n" --duration-s "$DURATION" --json | python3 -c '
import json, sys
r = json.load(sys.stdin)
l = r["latency_ms"]
print("| %d | %d | %.1f | %.1f | %.1f | %.1f | %s |" % (r["clients"], r["calls"], r["throughput_per_s"],
      l["p50"], l["p90"], l["p99"], ", ".join("%s %d" % kv for kv in r["status_counts"].items())))'
done
