#!/usr/bin/env bash
# Fuzzes the case reader for SECONDS seconds: tests/fuzz/run_fuzzer.sh SECONDS
#
# Builds build-fuzz/case_reader_fuzzer first if needed (clang++-14, POLYDEM_FUZZ=ON; Debian's
# clang-14 and libclang-rt-14-dev), then runs one libFuzzer worker (one core: the machine has
# two and the other is for whoever else is working) in fork mode, which carries on past a crash,
# a timeout or an out-of-memory so a long run finds more than the first one. Inputs are read
# with the case language's dictionary (case.dict). Crash inputs go to build-fuzz/fuzz-crashes/
# and make the script exit 1; new inputs are merged into tests/fuzz/corpus/ and the corpus is
# minimised again (the seed-* files, the repository's own cases and hand-made edge cases, always
# stay), so committing it keeps only inputs that reach code nothing else reaches.
set -euo pipefail
if [[ $# -ne 1 || ! $1 =~ ^[0-9]+$ ]]; then
  echo "usage: tests/fuzz/run_fuzzer.sh SECONDS" >&2
  exit 2
fi
seconds=$1
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$root/build-fuzz
corpus=$here/corpus
work=$build/fuzz-work        # what this run found, before minimising
crashes=$build/fuzz-crashes  # crash-*, timeout-*, oom-* inputs

if [[ ! -f $build/build.ninja ]]; then
  nice cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_COMPILER=clang++-14 -DPOLYDEM_FUZZ=ON
fi
nice cmake --build "$build" -j2 --target case_reader_fuzzer
fuzzer=$build/case_reader_fuzzer

mkdir -p "$work" "$crashes"
before=$(ls "$crashes" | wc -l)
# -timeout: an input read for more than 10 s is a hang (reading any case here takes
# milliseconds). -rss_limit_mb: the reader allocating gigabytes for a few bytes is a finding too.
# The `fuzz-N.log` of the worker is in the current directory, so run from the build directory.
(cd "$build" && nice "$fuzzer" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
  -dict="$here/case.dict" -artifact_prefix="$crashes/" "$work" "$corpus")

# Minimise: the smallest set of (committed + new) inputs with the same coverage, named by the
# SHA-1 of their contents; the seeds are kept under their own names and not twice.
fresh=$(mktemp -d "$build/fuzz-merge.XXXXXX")
(cd "$build" && "$fuzzer" -merge=1 -timeout=10 -rss_limit_mb=2048 "$fresh" "$corpus" "$work" 2>"$build/fuzz-merge.log") ||
  { echo "run_fuzzer.sh: minimising failed, see $build/fuzz-merge.log" >&2; exit 1; }
for seed in "$corpus"/seed-*; do rm -f "$fresh/$(sha1sum "$seed" | cut -d' ' -f1)"; done
find "$corpus" -maxdepth 1 -type f ! -name 'seed-*' -delete
mv "$fresh"/* "$corpus"/ 2>/dev/null || true
rmdir "$fresh"
echo "run_fuzzer.sh: corpus now $(ls "$corpus" | wc -l) files, $(du -sh "$corpus" | cut -f1)"

after=$(ls "$crashes" | wc -l)
if (( after > before )); then
  echo "run_fuzzer.sh: $((after - before)) new finding(s) in $crashes:" >&2
  ls -t "$crashes" | head -n $((after - before)) >&2
  exit 1
fi
