#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) and runs each for a bounded time on a
# copy of its committed corpus (fuzz/corpus/<name>/, dictionary fuzz/dict/<name>.dict
# when present). Prints executions and executions per second per target; exits
# non-zero when any target finds a crash, leak, timeout or out-of-memory, naming
# the input it saved.
#
# Environment:
#   GRASPD_FUZZ_BUILD_DIR  build folder (default build-fuzz; configured here with
#                          clang-14 and GRASPD_FUZZ=ON when it has no CMakeCache.txt)
#   FUZZ_SECONDS           seconds per target (default 15)
#   FUZZ_TARGETS           space-separated subset ("pcd rtde"); default every target built
#   FUZZ_ARTIFACTS         where crash inputs go (default <build>/fuzz-artifacts)
#   FUZZ_SEED              libFuzzer's -seed (default 1: the same inputs in the same order on every
#                          run, so a CI run explores a prefix of what a longer run here did and does
#                          not fail by chance; 0 = a random seed, for exploring)
#   JOBS                   build parallelism and fuzz targets run at once (default nproc)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${GRASPD_FUZZ_BUILD_DIR:-build-fuzz}"
[[ "$BUILD" = /* ]] || BUILD="$ROOT/$BUILD"
SECONDS_PER_TARGET="${FUZZ_SECONDS:-15}"
ARTIFACTS="${FUZZ_ARTIFACTS:-$BUILD/fuzz-artifacts}"
JOBS="${JOBS:-$(nproc)}"
SUPP="$ROOT/tools/sanitizers"

if [[ ! -f "$BUILD/CMakeCache.txt" ]]; then
  echo "[fuzz] configure $BUILD (clang-14, GRASPD_FUZZ=ON)"
  CC="${CC:-clang-14}" CXX="${CXX:-clang++-14}" cmake -S "$ROOT" -B "$BUILD" \
    -DCMAKE_BUILD_TYPE=Release -DGRASPD_FUZZ=ON -DGRASPD_BUILD_TESTS=OFF -DGRASPD_BUILD_BENCH=OFF
fi
if [[ -n "${FUZZ_TARGETS:-}" ]]; then
  read -r -a targets <<<"$FUZZ_TARGETS"
  echo "[fuzz] build ${targets[*]} in $BUILD (-j$JOBS)"
  cmake --build "$BUILD" -j"$JOBS" --target "${targets[@]/%/_fuzzer}"
else
  echo "[fuzz] build the fuzzers in $BUILD (-j$JOBS)"
  cmake --build "$BUILD" -j"$JOBS" --target fuzzers
  targets=()
  for corpus in "$ROOT"/fuzz/corpus/*/; do
    name="$(basename "$corpus")"
    [[ -x "$BUILD/fuzz/${name}_fuzzer" ]] && targets+=("$name")
  done
fi
if [[ ${#targets[@]} -eq 0 ]]; then
  echo "[fuzz] no fuzz targets in $BUILD/fuzz" >&2
  exit 1
fi

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$SUPP/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$SUPP/ubsan.supp"

WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
# Targets that need files (the capture readers) make them under $TMPDIR: here, removed at the end.
export TMPDIR="$WORK"
mkdir -p "$ARTIFACTS"

# fuzz_one NAME: runs one target on a copy of its corpus; writes its report line(s) to
# $WORK/NAME.report and its exit status to $WORK/NAME.status.
fuzz_one() {
  local name="$1" binary="$BUILD/fuzz/${1}_fuzzer" report="$WORK/$1.report"
  if [[ ! -x "$binary" ]]; then
    echo "[fuzz] $name: no binary $binary" >"$report"
    echo 1 >"$WORK/$name.status"
    return
  fi
  # A copy: the run adds the inputs it finds, the committed corpus stays as it is.
  local corpus="$WORK/corpus-$name"
  mkdir -p "$corpus"
  cp -r "$ROOT/fuzz/corpus/$name/." "$corpus/" 2>/dev/null || true
  local dict=()
  [[ -f "$ROOT/fuzz/dict/$name.dict" ]] && dict=(-dict="$ROOT/fuzz/dict/$name.dict")
  local log="$WORK/$name.log" status=0
  "$binary" -max_total_time="$SECONDS_PER_TARGET" -seed="${FUZZ_SEED:-1}" -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$ARTIFACTS/$name-" "${dict[@]}" "$corpus" \
    >"$log" 2>&1 || status=$?
  # A crash while loading the corpus leaves no stats lines: these may find nothing (|| true, or
  # pipefail would end the script before it names the failing target).
  local executions per_second coverage
  executions="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1 || true)"
  per_second="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1 || true)"
  coverage="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2 || true)"
  if [[ $status -ne 0 ]]; then
    local crash
    crash="$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)"
    {
      echo "[fuzz] FAIL $name (exit $status) after ${executions:-?} executions; input: ${crash:-none saved}"
      grep -E 'ERROR: |SUMMARY: |runtime error|GRASPD_CHECK|Check failed' "$log" | head -5 || true
      echo "[fuzz]   log: $ARTIFACTS/$name.log"
    } >"$report"
    cp "$log" "$ARTIFACTS/$name.log"
  else
    printf '[fuzz] ok   %-18s %10s executions %8s exec/s  coverage %s\n' "$name" \
      "${executions:-?}" "${per_second:-?}" "${coverage:-?}" >"$report"
  fi
  echo "$status" >"$WORK/$name.status"
}

# JOBS targets at a time (each libFuzzer process uses one core), reported in the targets' order.
printf '[fuzz] %d targets, %s s each, %d at a time\n' "${#targets[@]}" "$SECONDS_PER_TARGET" "$JOBS"
for name in "${targets[@]}"; do
  while (($(jobs -rp | wc -l) >= JOBS)); do wait -n || true; done
  fuzz_one "$name" &
done
wait
failed=()
for name in "${targets[@]}"; do
  cat "$WORK/$name.report"
  [[ "$(cat "$WORK/$name.status" 2>/dev/null)" == 0 ]] || failed+=("$name")
done

if [[ ${#failed[@]} -gt 0 ]]; then
  echo "[fuzz] FAILED: ${failed[*]} (inputs and logs in $ARTIFACTS)"
  exit 1
fi
echo "[fuzz] all ${#targets[@]} targets clean"
