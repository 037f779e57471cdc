#!/usr/bin/env bash
# The demo: set up the machine, build graspd and graspctl (Release, into
# build/), start graspd on 127.0.0.1:50051 (or a free port when that is taken),
# plan grasps on the built-in synthetic tabletop scene and write
#   out/demo.json  the answer (protobuf JSON, the proto's field names)
#   out/demo.png   boxes and grasps drawn over the camera image
#   out/demo.ply   the cloud with objects coloured and grasp markers
# then stop the server. Needs no outside data. GRASPD_BUILD_DIR picks another
# build folder (default build/).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash scripts/setup.sh
BUILD="${GRASPD_BUILD_DIR:-build}"
generator=()
# Ninja for a new build dir (scripts/test.sh does the same); an existing one keeps its generator.
[[ -f "$BUILD/CMakeCache.txt" ]] || generator=(-G Ninja)
cmake -S . -B "$BUILD" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD" -j2 --target graspd graspctl

GRASPD="$BUILD/server/graspd"
GRASPCTL="$BUILD/client/graspctl"
[[ -x "$GRASPD" ]] || GRASPD="$(find "$BUILD" -type f -name graspd -perm -u+x | head -n 1)"
[[ -x "$GRASPCTL" ]] || GRASPCTL="$(find "$BUILD" -type f -name graspctl -perm -u+x | head -n 1)"
[[ -n "$GRASPD" && -n "$GRASPCTL" ]] || { echo "demo: build produced no graspd/graspctl" >&2; exit 1; }

PORT=50051
if ! python3 -c 'import socket,sys; s=socket.socket(); s.bind(("127.0.0.1", int(sys.argv[1])))' "$PORT" 2>/dev/null; then
  PORT="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
fi
ADDR="127.0.0.1:$PORT"
mkdir -p out
"$GRASPD" --listen-address "$ADDR" >out/graspd.log 2>&1 &
SERVER_PID=$!
trap 'kill -TERM "$SERVER_PID" 2>/dev/null || true; wait "$SERVER_PID" 2>/dev/null || true' EXIT

echo "demo: waiting for graspd on $ADDR"
for _ in $(seq 1 100); do
  [[ "$("$GRASPCTL" --server "$ADDR" health 2>/dev/null || true)" == "SERVING" ]] && break
  kill -0 "$SERVER_PID" 2>/dev/null || { echo "demo: graspd exited; see out/graspd.log" >&2; exit 1; }
  sleep 0.2
done
"$GRASPCTL" --server "$ADDR" health

"$GRASPCTL" --server "$ADDR" plan --example --json --png out/demo.png --ply out/demo.ply >out/demo.json
python3 - out/demo.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print("demo: %d object(s), %d grasp(s), %.1f ms on the server" % (len(r["objects"]), len(r["grasps"]), r["total_ms"]))
for o in r["objects"]:
    c, s = o["centroid"], o["collision_box"]["size_m"]
    print("  object %d: centroid (%.3f, %.3f, %.3f) m, box %.3f x %.3f x %.3f m%s" % (
        o["id"], c.get("x", 0), c.get("y", 0), c.get("z", 0), s.get("x", 0), s.get("y", 0), s.get("z", 0),
        (", no grasp: " + o["no_grasp_reason"]) if o.get("no_grasp_reason") else ""))
for g in r["grasps"]:
    p = g["pose"]["position"]
    print("  grasp on object %d: %s at (%.3f, %.3f, %.3f) m, opening %.3f m" % (
        g["object_id"], g["approach"], p.get("x", 0), p.get("y", 0), p.get("z", 0), g["opening_m"]))
for t in r["stage_timings"]:
    print("  %-12s %.2f ms" % (t["stage"], t["ms"]))
PY
echo "demo: wrote out/demo.json, out/demo.png, out/demo.ply"
