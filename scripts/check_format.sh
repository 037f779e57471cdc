#!/usr/bin/env bash
# Fails when a tracked C++ file differs from clang-format's output (.clang-format).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
status=0
while IFS= read -r f; do
  if ! clang-format --dry-run -Werror "$f" >/dev/null 2>&1; then
    echo "not clang-formatted: $f (run: clang-format -i $f)"
    status=1
  fi
done < <(git ls-files '*.cc' '*.h')
exit $status
