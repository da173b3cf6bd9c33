#!/usr/bin/env bash
# CI's sanitizer jobs, after .ci/run has installed the packages: the whole test suite under
# AddressSanitizer + UndefinedBehaviorSanitizer, and the threaded tests (label `threads`) under
# ThreadSanitizer, each from the presets in CMakePresets.json (build-asan/, build-tsan/). Both
# jobs run even when the first fails, so one CI run shows every finding; exits 1 if either failed.
set -uo pipefail
cd "$(dirname "$0")/.."

job() {
  local preset=$1 start=$SECONDS
  echo "=== sanitizers: $preset ==="
  if cmake --preset "$preset" >/dev/null && cmake --build --preset "$preset" && ctest --preset "$preset"; then
    echo "=== sanitizers: $preset passed in $((SECONDS - start)) s ==="
  else
    echo "=== sanitizers: $preset FAILED after $((SECONDS - start)) s ===" >&2
    return 1
  fi
}

status=0
job asan || status=1
job tsan || status=1
exit $status
