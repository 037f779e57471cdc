#!/usr/bin/env bash
# Runs CTest on BUILD with the given args. When a test fails, the log ends with what each failed
# test printed (CI shows only the log's tail; with -j2 a failure's output is otherwise buried
# mid-log), then the failed tests run once more, alone, to say whether the failure repeats.
# The stage fails either way: the second run only informs.
# Usage: scripts/run_ctest.sh BUILD [ctest args]
set -uo pipefail
BUILD="$1"
shift
if ctest --test-dir "$BUILD" --output-on-failure "$@"; then exit 0; fi
tmp="$BUILD/Testing/Temporary"
cp "$tmp/LastTest.log" "$tmp/FirstRun.log" 2>/dev/null
cp "$tmp/LastTestsFailed.log" "$tmp/FirstRunFailed.log" 2>/dev/null
echo "[ctest] FAILED: $(cut -d: -f2- "$tmp/FirstRunFailed.log" 2>/dev/null | tr '\n' ' ')"
# LastTest.log holds each test as "N/M Testing: NAME" ... "<end of output>".
while IFS=: read -r _ name; do
  echo "[ctest] ---- output of $name (first run) ----"
  awk -v n="$name" '$0 ~ "^[0-9]+/[0-9]+ Testing: " { on = (substr($0, index($0, ": ") + 2) == n) }
                    on { print } /^<end of output>/ { on = 0 }' "$tmp/FirstRun.log" | tail -n 80
done <"$tmp/FirstRunFailed.log"
echo "[ctest] the failed tests once more, alone:"
if ctest --test-dir "$BUILD" --rerun-failed --output-on-failure -j1; then
  echo "[ctest] they passed when run again alone: flaky or load-dependent; the stage still fails"
else
  echo "[ctest] the failures repeat when run alone"
fi
exit 1
