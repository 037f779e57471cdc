#!/usr/bin/env bash
# CI smoke run of the physics benchmark (CTest: sim_bench_smoke_test): a real graspd on a free
# loopback port (with the GR-ConvNet model when the data has it), then graspd-sim-bench per
# planner — a few single-object scenes and one pile round, fixed seed — checking the protocol end
# to end and that the report is complete: every attempt line carries scene, seed, planner,
# outcome and one known reason; the summary carries GSR, DR, failures by reason, plan ms and the
# friction. A second run with the same seed must give the same lines (timings dropped). It
# asserts no success rate: it is a benchmark, not a test (bench/RESULTS.md has the figures).
# Usage: scripts/sim_bench_smoke.sh BUILD_DIR   (GRASPD_BIN / SIM_BENCH_BIN override the binaries)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:?usage: $0 BUILD_DIR}"
GRASPD="${GRASPD_BIN:-$BUILD/server/graspd}"
BENCH="${SIM_BENCH_BIN:-$BUILD/sim/bench_tool/graspd-sim-bench}"
DATA="${GRASP_DATA_DIR:-$ROOT/../shared/data}"
for bin in "$GRASPD" "$BENCH"; do
  [[ -x "$bin" ]] || { echo "FAIL: not built: $bin" >&2; exit 1; }
done
if [[ ! -d "$DATA/meshes/ycb" ]]; then
  if [[ "${CI:-}" == "true" ]]; then echo "FAIL: missing $DATA/meshes/ycb (CI=true)" >&2; exit 1; fi
  echo "SKIP: no $DATA/meshes/ycb (set GRASP_DATA_DIR)"; exit 0
fi

WORK="$(mktemp -d)"
SERVER_PID=""
cleanup() {
  [[ -z "$SERVER_PID" ]] || kill -KILL "$SERVER_PID" 2>/dev/null || true
  rm -rf "$WORK"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  tail -n 30 "$WORK/server.log" >&2 || true
  exit 1
}

MODEL_ARGS=()
MODEL="$DATA/models/grconvnet3_cornell_rgbd_ch16"
if [[ -d "$MODEL" ]]; then
  MODEL_ARGS=(--generative-model-dir "$MODEL"
              --generative-card-path "$ROOT/models/grconvnet3_cornell_rgbd_ch16/model_card.yaml")
fi
PORT="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
ADDR="127.0.0.1:$PORT"
"$GRASPD" --listen-address "$ADDR" "${MODEL_ARGS[@]}" >"$WORK/server.log" 2>&1 &
SERVER_PID=$!

# Bad options are refused naming the flag, before anything is simulated.
set +e
"$BENCH" --server "$ADDR" --planner nonsense >"$WORK/bad.out" 2>&1
rc=$?
set -e
[[ $rc -eq 2 ]] || fail "--planner nonsense exited $rc, expected 2"
grep -q -- "--planner" "$WORK/bad.out" || fail "the error does not name --planner: $(cat "$WORK/bad.out")"

for _ in $(seq 1 100); do  # the bench's own health check refuses a server that is not up yet
  "$BENCH" --server "$ADDR" --scene single --rounds 1 --planner box --json >/dev/null 2>&1 && break
  kill -0 "$SERVER_PID" 2>/dev/null || fail "graspd exited during start-up"
  sleep 0.3
done

run() {  # planner scene rounds out
  "$BENCH" --server "$ADDR" --planner "$1" --scene "$2" --rounds "$3" --objects 5 --seed 7 --json \
    >"$4" 2>"$4.err" || fail "graspd-sim-bench --planner $1 --scene $2 exited non-zero: $(tail -3 "$4.err")"
}
for planner in box antipodal auto generative; do
  run "$planner" single 3 "$WORK/$planner.single.jsonl"
  run "$planner" pile 1 "$WORK/$planner.pile.jsonl"
done
run box single 3 "$WORK/box.single.again.jsonl"

python3 - "$WORK" <<'PY' || fail "report check failed"
import json, pathlib, sys
work = pathlib.Path(sys.argv[1])
reasons = {"collision at pre-grasp", "collision on approach", "nothing between the fingers",
           "slipped during lift", "dropped during hold", "another object lifted"}
timing = {"plan_ms", "render_ms", "physics_s", "wall_s", "plan_ms_p50", "plan_ms_p99",
          "render_ms_p50", "physics_s_per_attempt_p50"}
def load(path):
    lines = [json.loads(l) for l in open(path) if l.strip()]
    assert lines and lines[-1].get("summary"), f"{path.name}: no summary line"
    return lines[:-1], lines[-1]
for planner in ["box", "antipodal", "auto", "generative"]:
    for scene in ["single", "pile"]:
        attempts, summary = load(work / f"{planner}.{scene}.jsonl")
        name = f"{planner}/{scene}"
        for a in attempts:
            for key in ["scene", "seed", "round", "attempt", "planner", "outcome", "reason", "plan_ms",
                        "camera_W"]:
                assert key in a, f"{name}: attempt without {key}: {a}"
            assert a["planner"] == planner and a["scene"] == scene, f"{name}: {a}"
            if a["outcome"] == "failure":
                assert a["reason"] in reasons, f"{name}: unknown reason {a['reason']!r}"
            elif a["outcome"] == "success":
                assert a["reason"] == "success" and "grasp_W" in a, f"{name}: {a}"
            else:
                assert a["outcome"] == "no_grasp", f"{name}: outcome {a['outcome']!r} (planner error?)"
        for key in ["gsr", "dr", "attempts", "successes", "failures", "plan_ms_p50", "plan_ms_p99",
                    "friction", "objects_placed", "objects_removed", "rounds", "sensor"]:
            assert key in summary, f"{name}: summary without {key}"
        assert summary["friction"] == 0.5, f"{name}: friction {summary['friction']}"
        executed = [a for a in attempts if a["outcome"] != "no_grasp"]
        assert summary["attempts"] == len(executed), f"{name}: attempts {summary['attempts']} != {len(executed)}"
        assert sum(summary["failures"].values()) + summary["successes"] == summary["attempts"], name
        expected_rounds = 3 if scene == "single" else 1
        assert summary["rounds"] == expected_rounds, f"{name}: rounds {summary['rounds']}"
        print(f"ok: {name}: {summary['attempts']} attempts, GSR {summary['gsr']:.2f}, DR {summary['dr']:.2f}, "
              f"failures {summary['failures']}")
strip = lambda rows: [{k: v for k, v in r.items() if k not in timing} for r in rows]
a, sa = load(work / "box.single.jsonl")
b, sb = load(work / "box.single.again.jsonl")
assert strip(a) == strip(b) and strip([sa]) == strip([sb]), "same seed, different report"
print("ok: the same seed gives the same report")
PY
kill -TERM "$SERVER_PID"
wait "$SERVER_PID" || fail "graspd did not exit cleanly"
SERVER_PID=""
echo "ok: sim bench smoke"
