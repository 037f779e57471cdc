#!/usr/bin/env bash
# Installs every Debian package graspd needs to build, test and benchmark.
# Idempotent: packages already present are skipped; apt-get update runs once
# per invocation and only when something is missing. Run as root (or via sudo).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build lld pkg-config git ca-certificates
  libpcl-dev libeigen3-dev libflann-dev
  libopencv-dev libopencv-contrib-dev
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler grpc-proto
  libspdlog-dev libfmt-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libmodbus-dev libtbb-dev
  libbullet-dev libembree-dev ccache
  clang-format
  procps python3 util-linux
  prometheus-cpp-dev openssl libssl-dev
  clang-14 libclang-rt-14-dev llvm-14
  podman debootstrap runc uidmap fuse-overlayfs podman-compose
  golang-github-containernetworking-plugin-dnsname
)

# Node.js/npm are only needed for buf; use the machine's own when present
# (Debian's nodejs conflicts with an npm installed outside apt).
if ! command -v npm >/dev/null 2>&1; then PACKAGES+=(nodejs npm); fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "[setup] installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update
  $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "[setup] all Debian packages present"
fi

# buf (protobuf linter) ships through npm; installed into the repo-local tools dir
# so nothing global is touched.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUF="$ROOT/.tools/node_modules/.bin/buf"
if [[ ! -x "$BUF" ]]; then
  echo "[setup] installing buf via npm"
  mkdir -p "$ROOT/.tools"
  (cd "$ROOT/.tools" && npm install --no-audit --no-fund --silent @bufbuild/buf@1 >/dev/null)
fi
echo "[setup] done"
