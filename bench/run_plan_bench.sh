#!/usr/bin/env bash
# Pipeline A per stage vs (a) the textbook PCL pipeline and (b) graspd's algorithm built from PCL's
# parts (bench/plan_bench.cc), one core, median of 20; (b) runs only where both find the same objects.
# Usage: bench/run_plan_bench.sh [build-dir]   (default: build)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
cmake --build "$BUILD" -j2 --target plan_bench >/dev/null
OUT="$(mktemp)"
taskset -c 0 "$BUILD/bench/plan_bench" --benchmark_repetitions=20 \
  --benchmark_report_aggregates_only=true --benchmark_format=json >"$OUT"
python3 - "$OUT" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
rows = {r["run_name"]: r for r in runs if r.get("aggregate_name") == "median"}
errors = {r["run_name"]: r.get("error_message", "") for r in runs if r.get("error_occurred")}
print("| cloud | graspd median ms | stages (crop / downsample / plane / cluster / boxes / grasps) ms "
      "| (a) PCL textbook ms | (a) ratio | (b) PCL like for like ms | (b) ratio | (b) objects, max centroid difference |")
print("|---|---|---|---|---|---|---|---|")
for name, r in rows.items():
    if not name.startswith("GraspdPlan/"): continue
    scene = name.split("/")[1]
    a = rows.get("PclTextbook/" + scene)
    b_name = "PclLikeForLike/" + scene
    b = rows.get(b_name)
    stages = " / ".join(f"{r.get(s + '_ms', 0):.2f}" for s in
                        ["crop", "downsample", "plane", "cluster", "boxes", "grasps"])
    cell_a = f"{a['real_time']:.1f} | {a['real_time'] / r['real_time']:.1f}x" if a else "– | –"
    if b:
        cell_b = (f"{b['real_time']:.1f} | {b['real_time'] / r['real_time']:.1f}x | "
                  f"{b['objects']:.0f} = {r['objects']:.0f}, {b['max_centroid_diff_mm']:.1f} mm")
    else:
        cell_b = "– | – | " + errors.get(b_name, "no run")
    print(f"| {scene} | {r['real_time']:.2f} | {stages} | {cell_a} | {cell_b} |")
PY
rm -f "$OUT"
