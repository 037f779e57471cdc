#!/usr/bin/env bash
# The container image, proven with podman (docs/architecture.md, Build environment:
# no Docker engine here):
#   1. a debian:bookworm-slim base from debootstrap --variant=minbase (this machine's
#      apt source), `podman import`ed and cached in build-container/ (git-ignored);
#   2. `cmake --install` of the native build into docker/staging/ and
#      `podman build --target runtime-prebuilt` (no second compile);
#   3. three starts of the image: each waits for grpc.health.v1 SERVING, the first
#      also runs `podman healthcheck run`, plans grasps with graspctl, checks the
#      process is not root, then SIGTERM: exit code 0 and the "stopped" log line.
# Prints the image size and the median start -> SERVING time. Removes its
# containers and staging folder on exit (the images stay as a cache).
# Usage: scripts/container_test.sh [BUILD_DIR]   (default build/, fully built)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
CACHE="$ROOT/build-container"
STAGE="$ROOT/docker/staging"
BASE_IMAGE="docker.io/library/debian:bookworm-slim"
IMAGE="localhost/graspd:latest"
PROBE="$BUILD/client/health_probe/graspd-health-probe"
GRASPCTL="$BUILD/client/graspctl"
mkdir -p "$CACHE"
CONTAINERS=()
cleanup() {
  for c in "${CONTAINERS[@]}"; do podman rm -f -t 0 "$c" >/dev/null 2>&1 || true; done
  rm -rf "$STAGE"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
log() { echo "[container] $*"; }
now_ms() { date +%s%3N; }
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
for bin in "$PROBE" "$GRASPCTL"; do [[ -x "$bin" ]] || fail "not built: $bin"; done
command -v podman >/dev/null || fail "podman is not installed (scripts/setup.sh)"

# podman's default ulimits cannot be applied inside this machine's sandbox.
export CONTAINERS_CONF="$CACHE/containers.conf"
printf '[containers]\ndefault_ulimits = []\n' >"$CONTAINERS_CONF"

# --- 1. the base image ------------------------------------------------------
# This machine's Debian mirror (deb822 .sources or a one-line sources.list).
debian_mirror() {
  local uri
  uri="$(awk '/^URIs:/ {u = $2} /^Suites:/ && / bookworm( |$)/ {print u; exit}' \
    /etc/apt/sources.list.d/*.sources 2>/dev/null || true)"
  [[ -n "$uri" ]] || uri="$(awk '$1 == "deb" && $3 == "bookworm" {print $2; exit}' \
    /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null || true)"
  echo "${uri:-http://deb.debian.org/debian}"
}
BASE_TAR="$CACHE/debian-bookworm-minbase.tar"
if [[ ! -s "$BASE_TAR" ]]; then
  MIRROR="$(debian_mirror)"
  log "debootstrap --variant=minbase bookworm from $MIRROR (cached in $BASE_TAR)"
  ROOTFS="$CACHE/rootfs"
  rm -rf "$ROOTFS"
  debootstrap --variant=minbase bookworm "$ROOTFS" "$MIRROR" >"$CACHE/debootstrap.log" 2>&1 ||
    { tail -n 20 "$CACHE/debootstrap.log" >&2; fail "debootstrap"; }
  SECURITY="$(awk '/^URIs:/ {u = $2} /^Suites:/ && /bookworm-security/ {print u; exit}' \
    /etc/apt/sources.list.d/*.sources 2>/dev/null || true)"
  {
    echo "deb $MIRROR bookworm main"
    echo "deb $MIRROR bookworm-updates main"
    [[ -z "$SECURITY" ]] || echo "deb $SECURITY bookworm-security main"
  } >"$ROOTFS/etc/apt/sources.list"
  # This machine's apt proxy and validity settings, so apt inside builds works the same.
  grep -rhE '^\s*Acquire::' /etc/apt/apt.conf.d/ >"$ROOTFS/etc/apt/apt.conf.d/90host" || true
  # As debian:*-slim: no docs, man pages or translations from later installs; no .deb cache.
  cat >"$ROOTFS/etc/dpkg/dpkg.cfg.d/slim" <<'CFG'
path-exclude /usr/share/doc/*
path-include /usr/share/doc/*/copyright
path-exclude /usr/share/man/*
path-exclude /usr/share/info/*
path-exclude /usr/share/locale/*
path-include /usr/share/locale/locale.alias
CFG
  printf 'APT::Install-Recommends "false";\nAPT::Install-Suggests "false";\n' \
    >"$ROOTFS/etc/apt/apt.conf.d/90slim"
  rm -rf "$ROOTFS"/var/lib/apt/lists/* "$ROOTFS"/var/cache/apt/archives/*.deb \
    "$ROOTFS"/usr/share/doc/* "$ROOTFS"/usr/share/man/* "$ROOTFS"/usr/share/info/*
  tar -C "$ROOTFS" -cf "$BASE_TAR.tmp" . && mv "$BASE_TAR.tmp" "$BASE_TAR"
  rm -rf "$ROOTFS"
  podman rmi -f "$BASE_IMAGE" >/dev/null 2>&1 || true
fi
if ! podman image exists "$BASE_IMAGE"; then
  log "podman import $BASE_TAR as $BASE_IMAGE"
  podman import --change 'CMD ["/bin/bash"]' "$BASE_TAR" "$BASE_IMAGE" >/dev/null
fi

# --- 2. the runtime-prebuilt image -------------------------------------------
rm -rf "$STAGE"
cmake --install "$BUILD" --prefix "$STAGE/opt/graspd" --strip >/dev/null
for bin in graspd graspctl graspd-bridge graspd-ur-sim graspd-gripper-sim graspd-health-probe; do
  [[ -x "$STAGE/opt/graspd/bin/$bin" ]] || fail "cmake --install did not install bin/$bin"
done
# The image installs docker/runtime-packages.txt: it must name what the binaries link.
if ! diff -u "$ROOT/docker/runtime-packages.txt" \
  <("$ROOT/docker/runtime_packages.sh" "$STAGE/opt/graspd") >&2; then
  fail "docker/runtime-packages.txt is stale: docker/runtime_packages.sh PREFIX > docker/runtime-packages.txt"
fi
log "podman build --target runtime-prebuilt -t $IMAGE"
build_start=$(now_ms)
podman build --isolation chroot --network host --format docker -f "$ROOT/docker/Dockerfile" \
  --target runtime-prebuilt -t "$IMAGE" "$ROOT" >"$CACHE/podman-build.log" 2>&1 ||
  { tail -n 30 "$CACHE/podman-build.log" >&2; fail "podman build"; }
build_ms=$(($(now_ms) - build_start))
IMAGE_BYTES="$(podman image inspect --format '{{.Size}}' "$IMAGE")"
[[ "$(podman image inspect --format '{{.Config.User}}' "$IMAGE")" == "10001" ]] ||
  fail "the image does not run as user 10001"

# --- 3. run it ---------------------------------------------------------------
# One start: prints "<container> <ms from podman run to SERVING> <ms podman run took>".
start_graspd() {
  local port="$1" name="graspd-ctest-$$-$2" start
  start=$(now_ms)
  podman --runtime runc run -d --network host --name "$name" \
    --health-cmd "graspd-health-probe --address 127.0.0.1:$port --timeout-ms 3000" \
    --health-interval disable "$IMAGE" \
    graspd --config /opt/graspd/share/graspd/graspd.yaml --listen-address "127.0.0.1:$port" \
    --metrics-listen-address "127.0.0.1:$(free_port)" >/dev/null
  CONTAINERS+=("$name")
  local started=$(($(now_ms) - start))
  for i in $(seq 1 1200); do
    if "$PROBE" --address "127.0.0.1:$port" --timeout-ms 1000 >/dev/null 2>&1; then
      echo "$name $(($(now_ms) - start)) $started"
      return
    fi
    # podman inspect takes a while here: look for an early exit only now and then.
    if ((i % 20 == 0)) && [[ "$(podman inspect --format '{{.State.Running}}' "$name")" != "true" ]]; then
      podman logs "$name" >&2
      fail "graspd exited before SERVING"
    fi
    sleep 0.05
  done
  podman logs "$name" >&2
  fail "graspd in the container never reported SERVING"
}
# SIGTERM: graspd drains, exits 0 and logs "stopped" last.
stop_graspd() {
  local name="$1" code
  podman kill --signal TERM "$name" >/dev/null
  code="$(podman wait "$name")"
  [[ "$code" == "0" ]] || { podman logs "$name" >&2; fail "exit code $code after SIGTERM"; }
  podman logs "$name" 2>&1 | tail -n 1 | grep -q '"event":"stopped"' ||
    { podman logs "$name" >&2; fail "no \"stopped\" log line after SIGTERM"; }
  podman rm "$name" >/dev/null
}

SERVING_MS=()
for run in 1 2 3; do
  PORT="$(free_port)"
  read -r NAME MS RUN_MS < <(start_graspd "$PORT" "$run")
  SERVING_MS+=("$MS")
  log "start $run: SERVING after $MS ms (podman run returned after $RUN_MS ms)"
  if [[ "$run" == 1 ]]; then
    podman healthcheck run "$NAME" >/dev/null || fail "podman healthcheck run: unhealthy"
    log "podman healthcheck run: healthy"
    uid="$(podman exec "$NAME" id -u)"
    [[ "$uid" != "0" ]] || fail "graspd runs as root in the container"
    log "graspd runs as uid $uid"
    "$GRASPCTL" --server "127.0.0.1:$PORT" plan --example --json >"$CACHE/plan.json" ||
      fail "graspctl plan against the container"
    grasps="$(python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1])).get("grasps", [])))' \
      "$CACHE/plan.json")"
    [[ "$grasps" -gt 0 ]] || fail "the container planned no grasps on the example scene"
    log "graspctl plan --example: $grasps grasps"
  fi
  stop_graspd "$NAME"
  log "start $run: SIGTERM -> exit 0, \"stopped\" logged"
done

MEDIAN_MS="$(printf '%s\n' "${SERVING_MS[@]}" | sort -n | sed -n 2p)"
echo "image $IMAGE: $IMAGE_BYTES bytes ($((IMAGE_BYTES / 1024 / 1024)) MiB); build ${build_ms} ms"
echo "container start -> SERVING: median ${MEDIAN_MS} ms of 3 (${SERVING_MS[*]} ms); load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "ok: container built, served, planned, ran as non-root and stopped cleanly"
