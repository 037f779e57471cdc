#!/usr/bin/env bash
# A robot cell on this machine, every part its own process over loopback:
# graspd, two simulated UR5 controllers (graspd-ur-sim), two simulated OnRobot
# RG6 grippers (graspd-gripper-sim) and graspd-bridge with a generated cell
# file; then `graspctl robots` and `graspctl pick --robot cell-1 --example`
# (the synthetic tabletop; its table frame is the cell frame) with a place pose.
# Exits 0 only when the pick reaches PLACED. Every port is chosen free.
# Usage: scripts/robot_demo.sh [BUILD_DIR]   (default build/; run ./scripts/demo.sh once to build)
#   OUT_DIR keeps the logs and the cell file (default: a temporary folder).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
GRASPD="$BUILD/server/graspd"
GRASPCTL="$BUILD/client/graspctl"
UR_SIM="$BUILD/robot_bridge/sim/graspd-ur-sim"
RG_SIM="$BUILD/robot_bridge/sim/graspd-gripper-sim"
BRIDGE="$BUILD/robot_bridge/bridge/graspd-bridge"
for bin in "$GRASPD" "$GRASPCTL" "$UR_SIM" "$RG_SIM" "$BRIDGE"; do
  [[ -x "$bin" ]] || { echo "FAIL: not built: $bin" >&2; exit 1; }
done
WORK="${OUT_DIR:-$(mktemp -d)}"
mkdir -p "$WORK"
PIDS=()
cleanup() {
  for pid in "${PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  sleep 0.3
  for pid in "${PIDS[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  [[ -n "${OUT_DIR:-}" ]] || rm -rf "$WORK"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for log in "$WORK"/*.log; do echo "--- $log (tail)" >&2; tail -n 15 "$log" >&2; done
  exit 1
}
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
# Starts a simulator (in this shell, so cleanup can stop it) and waits for its "ready" line.
start_sim() {  # name command...
  local name="$1"; shift
  "$@" >"$WORK/$name.out" 2>"$WORK/$name.log" &
  PIDS+=($!)
  for _ in $(seq 1 100); do
    grep -q '^ready' "$WORK/$name.out" 2>/dev/null && return
    sleep 0.05
  done
  fail "$name did not become ready"
}
ready_line() { grep '^ready' "$WORK/$1.out"; }
port_of() { sed -n "s/.*$1=\([0-9]*\).*/\1/p" <<<"$2"; }

ADDR="127.0.0.1:$(free_port)"
"$GRASPD" --listen-address "$ADDR" >"$WORK/graspd.log" 2>&1 &
PIDS+=($!)

declare -A BASE=([left]="[-0.5, 0.0, 0.0]" [right]="[0.5, 0.0, 0.0]")
declare -A YAW=([left]=180 [right]=0)
# The demo (and its CTest) runs on shared 2-core machines beside other tests: a 100 ms watchdog lapsed
# there once when the bridge was descheduled, ending both arms' programs mid-move. 500 ms is still a
# stop within half a second; the watchdog's own bound is tested by ExternalControlProgramWatchdogTest
# and PickEndToEndTest (100 ms), and cell.example.yaml keeps 100 ms for a real cell.
WATCHDOG_MS="${GRASPD_DEMO_WATCHDOG_MS:-500}"
ARMS=""
for arm in left right; do
  start_sim "ur_$arm" "$UR_SIM" --rtde-port 0 --primary-port 0 --secondary-port 0 --dashboard-port 0
  start_sim "rg_$arm" "$RG_SIM" --type onrobot_rg6 --port 0 --object-width-m 0.05
  ready="$(ready_line "ur_$arm")"
  grip="$(ready_line "rg_$arm")"
  ARMS+="
  - name: $arm
    model: ur5
    auto_enable: true  # the simulated controllers start powered off; the demo lets the bridge enable them
    base: {position: ${BASE[$arm]}, rpy_deg: [0, 0, ${YAW[$arm]}]}
    controller: {host: 127.0.0.1, rtde_port: $(port_of rtde "$ready"), dashboard_port: $(port_of dashboard "$ready"), script_port: $(port_of secondary "$ready")}
    external_control: {listen_host: 127.0.0.1, robot_reachable_host: 127.0.0.1, reverse_port: $(free_port), trajectory_port: $(free_port), script_command_port: $(free_port), watchdog_ms: $WATCHDOG_MS}
    gripper: {type: onrobot_rg6, host: 127.0.0.1, port: ${grip#ready }, tcp_offset_m: 0.20}
    workspace: {min: [-1.5, -1.0, -0.05], max: [1.5, 1.0, 1.0]}
    caps: {max_joint_speed_rad_s: 2.0, max_joint_accel_rad_s2: 20.0, max_tool_speed_m_s: 1.0}"
done
cat >"$WORK/cell.yaml" <<YAML
robot_name: cell-1
frame_id: cell
graspd_address: $ADDR
table_height_m: 0.0
arms:$ARMS
YAML

for _ in $(seq 1 100); do
  [[ "$("$GRASPCTL" --server "$ADDR" health 2>/dev/null || true)" == "SERVING" ]] && break
  sleep 0.1
done
"$BRIDGE" --cell "$WORK/cell.yaml" >"$WORK/bridge.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 1 100); do
  "$GRASPCTL" --server "$ADDR" robots 2>/dev/null | grep -q '^cell-1' && break
  sleep 0.1
done
"$GRASPCTL" --server "$ADDR" robots || fail "graspctl robots"
"$GRASPCTL" --server "$ADDR" pick --robot cell-1 --example --place 0.0,0.25,0.08,1,0,0,0 \
  | tee "$WORK/pick.txt" || fail "the pick did not succeed"
grep -q "PLACED" "$WORK/pick.txt" || fail "the pick did not reach PLACED"
echo "ok: picked and placed${OUT_DIR:+ (logs in $WORK)}"
