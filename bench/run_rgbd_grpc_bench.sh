#!/usr/bin/env bash
# PlanGrasps through gRPC on the TUM RGB-D frame (640x480, 16-bit PNG depth + PNG colour,
# ../shared/data/rgbd/open3d): pipeline B "grasp the bottle" against a graspd with the
# Yolo-Fastest 1.1 XL detector, and pipeline C on the whole image (`--planner generative --target
# chair`) against the same graspd with the GR-ConvNet model. CALLS calls each, one at a time,
# after one untimed warm-up call per case (pipeline C's first call builds OpenCV's net for the
# input size). Prints per case the medians (and ranges) of the client's wall time per call and of
# each server stage timing, the grasps of each call and the last call's objects (label and
# detector confidence). Needs graspd and graspctl built in BUILD (cmake --build build --target
# graspd graspctl). DETECTOR=regular uses Yolo-Fastest 1.1 instead of the XL model; CASES="b",
# "c" or "b c" (default) picks the pipelines.
# Usage: bench/run_rgbd_grpc_bench.sh [build-dir] [calls]   (default build, 9)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
CALLS="${2:-9}"
DATA="${GRASP_DATA_DIR:-$ROOT/../shared/data}"
DET="$DATA/detector/yolo-fastest-1.1"
MODEL="$DATA/models/grconvnet3_cornell_rgbd_ch16"
RGBD="$DATA/rgbd/open3d"
case "${DETECTOR:-xl}" in
  xl) WEIGHTS=yolo-fastest-1.1-xl ;;
  regular) WEIGHTS=yolo-fastest-1.1 ;;
  *) echo "DETECTOR must be xl or regular" >&2; exit 2 ;;
esac
PORT="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
ADDR="127.0.0.1:$PORT"
"$BUILD/server/graspd" --listen-address "$ADDR" --log-level warn \
  --detector-model-path "$DET/$WEIGHTS.weights" \
  --detector-config-path "$DET/$WEIGHTS.cfg" --detector-names-path "$DET/coco.names" \
  --generative-model-dir "$MODEL" \
  --generative-card-path "$ROOT/models/grconvnet3_cornell_rgbd_ch16/model_card.yaml" \
  >/tmp/graspd_rgbd_bench.$$.log 2>&1 &
PID=$!
trap 'kill -TERM $PID 2>/dev/null || true; wait $PID 2>/dev/null || true' EXIT
for _ in $(seq 1 300); do
  [[ "$("$BUILD/client/graspctl" --server "$ADDR" health 2>/dev/null || true)" == SERVING ]] && break
  sleep 0.1
done
GRASPCTL="$BUILD/client/graspctl" ADDR="$ADDR" RGBD="$RGBD" CALLS="$CALLS" CASES="${CASES:-b c}" \
  WEIGHTS="$WEIGHTS" python3 - <<'EOF'
import json, os, statistics, subprocess, time

rgbd = os.environ["RGBD"]
base = [os.environ["GRASPCTL"], "--server", os.environ["ADDR"], "plan",
        "--depth", f"{rgbd}/TUM_depth.png", "--color", f"{rgbd}/TUM_color.png",
        "--intrinsics", f"{rgbd}/camera_primesense.json", "--depth-scale", "0.0002", "--json"]
cases = {"b": (f"pipeline B, grasp the bottle ({os.environ['WEIGHTS']})", ["--target", "bottle"]),
         "c": ("pipeline C, whole image, generative, chair", ["--planner", "generative", "--target", "chair"])}
calls = int(os.environ["CALLS"])

def call(extra):
    start = time.monotonic()
    out = subprocess.run(base + extra, check=True, capture_output=True, text=True).stdout
    wall_ms = 1e3 * (time.monotonic() - start)
    r = json.loads(out)
    timings = {"server total_ms": r.get("total_ms", 0.0)}
    timings.update({t["stage"]: t["ms"] for t in r.get("stage_timings", [])})
    objects = ["%s %.2f" % (o.get("label", ""), o.get("confidence", 0.0)) for o in r.get("objects", [])]
    return wall_ms, timings, len(r.get("grasps", [])), objects

for key in os.environ["CASES"].split():
    name, extra = cases[key]
    call(extra)  # warm-up, untimed
    walls, stages, grasps = [], {}, []
    for _ in range(calls):
        wall, timings, n, objects = call(extra)
        walls.append(wall)
        grasps.append(n)
        for stage, ms in timings.items():
            stages.setdefault(stage, []).append(ms)
    def fmt(v):
        return "%.1f (%.1f-%.1f)" % (statistics.median(v), min(v), max(v))
    print(f"{name}: {calls} calls, median (min-max) ms")
    print(f"  client wall per call: {fmt(walls)}")
    for stage, v in stages.items():
        print(f"  {stage}: {fmt(v)}")
    print(f"  grasps per call: {grasps}")
    print(f"  objects (last call): {', '.join(objects)}")
EOF
