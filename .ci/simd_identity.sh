#!/usr/bin/env bash
# The avx2 build (cmake -DPOLYDEM_SIMD=avx2) must give the same bits as the portable sse2 build:
# builds it in build-avx2/ beside the README's build/ and runs the same cases in both, on 2
# threads, comparing the state hash and the bytes of the files the runs write (those that hold
# timings, the date or the command line aside: summary.json, log.polydem, checkpoints).
# Exits 1 on any difference. On a CPU without AVX2 there is nothing to compare, and it says so.
# About 3 minutes on 2 cores, most of it the build.
#   .ci/simd_identity.sh            (after the README's build; CI runs it)
set -euo pipefail
cd "$(dirname "$0")/.."
if ! grep -qw avx2 /proc/cpuinfo; then
  echo "simd_identity: this CPU has no AVX2: nothing to compare"
  exit 0
fi
[ -x build/polydem ] || { echo "simd_identity: build/polydem missing: build first (README, Quick start)" >&2; exit 1; }
grep -q '^POLYDEM_SIMD:STRING=sse2$' build/CMakeCache.txt ||
  { echo "simd_identity: build/ is not the portable build (POLYDEM_SIMD=sse2)" >&2; exit 1; }
cmake -S . -B build-avx2 -G Ninja -DCMAKE_BUILD_TYPE=Release -DPOLYDEM_SIMD=avx2 > /dev/null
cmake --build build-avx2 -j2 --target polydem > /dev/null
work=$(mktemp -d /tmp/polydem-simd.XXXXXX)
trap 'rm -rf "$work"' EXIT
hash_of() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["state_hash"])' "$1/summary.json"; }
status=0
for case in heptagons_in_box discs_in_box; do
  for build in build build-avx2; do
    "$build/polydem" run "cases/$case.case" --threads 2 --out "$work/$build/$case" --quiet > /dev/null
  done
  sse2=$(hash_of "$work/build/$case")
  avx2=$(hash_of "$work/build-avx2/$case")
  if [ "$sse2" != "$avx2" ]; then
    echo "simd_identity: $case: state hash $sse2 (sse2) against $avx2 (avx2)" >&2
    status=1
  fi
  # The files the run writes at the top of its directory. Left out: summary.json and log.polydem,
  # which hold timings, the date and the command line; the checkpoint/ directory, whose files
  # carry the stage timers (the state in them is what the state hash compares); the lock.
  for f in "$work/build/$case"/*; do
    name=$(basename "$f")
    case "$name" in summary.json|log.polydem|checkpoint) continue ;; esac
    cmp -s "$f" "$work/build-avx2/$case/$name" || { echo "simd_identity: $case: $name differs" >&2; status=1; }
  done
  if [ $status -eq 0 ]; then echo "simd_identity: $case: same state hash ($sse2) and the same files from sse2 and avx2"; fi
done
exit $status
