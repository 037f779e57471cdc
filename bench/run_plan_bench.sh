#!/usr/bin/env bash
# Pipeline A per stage vs the textbook PCL pipeline, one core, median of 20.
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
rows = {r["name"]: r for r in json.load(open(sys.argv[1]))["benchmarks"]
        if r.get("aggregate_name") == "median"}
print("| cloud | graspd median ms | stages (crop / downsample / plane / cluster / boxes / grasps) ms | PCL textbook median ms | speed-up |")
print("|---|---|---|---|---|")
for name, r in rows.items():
    if not name.startswith("GraspdPlan/"): continue
    scene = name.split("/")[1].replace("_median", "")
    base = rows.get(name.replace("GraspdPlan", "PclTextbook"))
    stages = " / ".join(f"{r.get(s + '_ms', 0):.2f}" for s in
                        ["crop", "downsample", "plane", "cluster", "boxes", "grasps"])
    ratio = base["real_time"] / r["real_time"] if base else float("nan")
    print(f"| {scene} | {r['real_time']:.2f} | {stages} | {base['real_time']:.1f} | {ratio:.1f}x |")
PY
rm -f "$OUT"
