#!/usr/bin/env bash
# The physics benchmark's figures (bench/RESULTS.md "Physics benchmark"): every planner through a
# real graspd on loopback — box, antipodal, auto (organized cloud in the table frame), generative
# analytic (no model configured) and generative GR-ConvNet (RGB-D) — on single-object scenes, piles
# and packed scenes of 5 of the twelve YCB objects, friction 0.5, the structured-light sensor,
# seed 1. Prints one markdown row per (planner, scene) and keeps every report under OUT.
# Usage: bench/run_sim_bench.sh [build-dir] [out-dir]
#   SINGLE_ROUNDS (100), PILE_ROUNDS (50), PACKED_ROUNDS (50), SEED (1) override the sizes.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
OUT="${2:-$ROOT/out/sim_bench}"
DATA="${GRASP_DATA_DIR:-$ROOT/../shared/data}"
cmake --build "$BUILD" --target graspd graspd-sim-bench >/dev/null
mkdir -p "$OUT"
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
PIDS=()
trap 'for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done' EXIT
start() {  # name extra-args...; sets ADDR
  local name="$1"; shift
  ADDR="127.0.0.1:$(free_port)"
  "$BUILD/server/graspd" --listen-address "$ADDR" "$@" >"$OUT/graspd_$name.log" 2>&1 &
  PIDS+=($!)
  for _ in $(seq 1 100); do
    "$BUILD/sim/bench_tool/graspd-sim-bench" --server "$ADDR" --rounds 1 --planner box >/dev/null 2>&1 && return
    sleep 0.3
  done
  echo "graspd ($name) did not start" >&2; exit 1
}
start plain
PLAIN="$ADDR"
start grconvnet --generative-model-dir "$DATA/models/grconvnet3_cornell_rgbd_ch16" \
  --generative-card-path "$ROOT/models/grconvnet3_cornell_rgbd_ch16/model_card.yaml"
MODEL="$ADDR"

run() {  # label server planner scene rounds
  "$BUILD/sim/bench_tool/graspd-sim-bench" --server "$2" --planner "$3" --scene "$4" --rounds "$5" \
    --objects 5 --seed "${SEED:-1}" --out "$OUT/$1.$4" >"$OUT/$1.$4.txt"
}
for scene_rounds in "single ${SINGLE_ROUNDS:-100}" "pile ${PILE_ROUNDS:-50}" "packed ${PACKED_ROUNDS:-50}"; do
  set -- $scene_rounds
  run box "$PLAIN" box "$1" "$2"
  run antipodal "$PLAIN" antipodal "$1" "$2"
  run auto "$PLAIN" auto "$1" "$2"
  run generative_analytic "$PLAIN" generative "$1" "$2"
  run generative_grconvnet "$MODEL" generative "$1" "$2"
done
python3 - "$OUT" <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
print("| planner | scene | rounds | attempts | GSR | DR | no grasp | failures by reason | plan ms p50 | render ms p50 | physics s / attempt p50 | wall s |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for label in ["box", "antipodal", "auto", "generative_analytic", "generative_grconvnet"]:
    for scene in ["single", "pile", "packed"]:
        path = out / f"{label}.{scene}" / "summary.json"
        if not path.exists(): continue
        s = json.load(open(path))
        failures = ", ".join(f"{k} {v}" for k, v in sorted(s["failures"].items())) or "none"
        print(f"| {label} | {scene} | {s['rounds']} | {s['attempts']} | {100*s['gsr']:.1f} % | {100*s['dr']:.1f} % | "
              f"{s['no_grasp']} | {failures} | {s['plan_ms_p50']:.1f} | {s['render_ms_p50']:.1f} | "
              f"{s['physics_s_per_attempt_p50']:.2f} | {s['wall_s']:.0f} |")
PY
# Per object: successes / attempts (attempts with a grasp; no-grasp rounds name no object).
python3 - "$OUT" <<'PY'
import collections, json, pathlib, sys
out = pathlib.Path(sys.argv[1])
print()
print("| planner | scene | per object: successes / attempts |")
print("|---|---|---|")
for label in ["box", "antipodal", "auto", "generative_analytic", "generative_grconvnet"]:
    for scene in ["single", "pile", "packed"]:
        path = out / f"{label}.{scene}" / "attempts.jsonl"
        if not path.exists(): continue
        counts = collections.defaultdict(collections.Counter)
        for line in open(path):
            a = json.loads(line)
            if a["outcome"] != "no_grasp": counts[a["object"]][a["outcome"]] += 1
        row = ", ".join(f"{name.removeprefix('Ycb')} {c['success']}/{sum(c.values())}"
                        for name, c in sorted(counts.items()))
        print(f"| {label} | {scene} | {row} |")
PY
