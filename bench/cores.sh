#!/usr/bin/env bash
# Are this machine's cores even? The same packing timed on each core alone (pinned with
# taskset), then shared by all of them, interleaved for R rounds.
#   bench/cores.sh [POLYDEM] [SHAPE] [N]      defaults: build/polydem, heptagon, 4500
#   ROUNDS=R bench/cores.sh ...               rounds (default 4)
# On a virtual machine one core can run a quarter slower than the other for minutes (presumably
# a host thread beside it), and a two-thread figure over a one-thread figure then says as much
# about the host as about the code. Per round this prints each core's rate alone, the shared
# rate, and two ratios of them:
#   shared / core 0         two threads over one as the performance goals state it, the one
#                           thread pinned to core 0;
#   shared / sum of cores   the parallel efficiency against what the cores delivered alone,
#                           1.0 for perfect sharing whatever the host did to either core.
# Appends every round to bench/results/cores-<date>-<commit>.csv. 4 rounds of 4500 heptagons
# take about 4 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
polydem=${1:-build/polydem}
shape=${2:-heptagon}
n=${3:-4500}
rounds=${ROUNDS:-4}
command -v taskset > /dev/null || { echo "cores.sh: needs taskset (Debian package util-linux)" >&2; exit 1; }
cores=$(nproc)
[ "$cores" -ge 2 ] || { echo "cores.sh: one core only: nothing to compare" >&2; exit 1; }
out=bench/results/cores-$(date +%Y-%m-%d)-$(git rev-parse --short HEAD 2>/dev/null || echo unknown).csv
work=$(mktemp -d /tmp/polydem-cores.XXXXXX)
trap 'rm -rf "$work"' EXIT
[ -x "$polydem" ] || { echo "cores.sh: $polydem: no such program (build first, or pass its path)" >&2; exit 1; }
echo "cores: warming up $n ${shape}s" >&2
if ! "$polydem" bench --shape "$shape" --particles "$n" --steps 1 --repeat 1 --save "$work/packing" > /dev/null 2> "$work/warmup.err"; then
  cat "$work/warmup.err" >&2
  exit 1
fi
# rate THREADS [PREFIX...]: the median of 3 repetitions of 3000 steps, every step shared (no
# switch to one thread), run under PREFIX (taskset).
rate() {
  local threads=$1
  shift
  "$@" "$polydem" bench --from "$work/packing" --threads "$threads" --steps 3000 --repeat 3 --share-passes always 2> /dev/null |
    /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["particle_steps_per_second"])'
}
[ -f "$out" ] || echo "shape,particles,round,cores,$(seq -s, -f 'core%g_alone' 0 $((cores - 1))),shared,shared_over_core0,shared_over_sum,cpu" > "$out"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//; s/,/ /g')
for round in $(seq "$rounds"); do
  alone=()
  for c in $(seq 0 $((cores - 1))); do
    echo "cores: round $round of $rounds, core $c alone" >&2
    alone+=("$(rate 1 taskset -c "$c")")
  done
  echo "cores: round $round of $rounds, $cores threads" >&2
  shared=$(rate "$cores")
  /usr/bin/python3 - "$shape" "$n" "$round" "$cores" "$shared" "$cpu" "${alone[@]}" <<'EOF' | tee -a "$out"
import sys
shape, n, rnd, cores, shared, cpu = sys.argv[1:7]
alone = [float(x) for x in sys.argv[7:]]
shared = float(shared)
print(",".join([shape, n, rnd, cores] + [f"{a:.6g}" for a in alone] +
               [f"{shared:.6g}", f"{shared / alone[0]:.3f}", f"{shared / sum(alone):.3f}", cpu]))
EOF
done
echo "cores: $out" >&2
