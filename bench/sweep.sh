#!/usr/bin/env bash
# Throughput sweep: heptagons and discs, N = 1k, 4.5k, 16k, 64k, 1 and 2 threads, with
# `polydem bench` (dense settled packing, 67 rows deep from 4500 up, warmed up once and saved,
# then 3 timed repetitions per thread count). Appends to bench/results/sweep-<date>-<commit>.csv
# with the peak resident memory per particle, the machine's core count and CPU. The whole sweep
# took 16 minutes on 2 cores (2026-12-13, commit dc2f129), most of it the 64000-heptagon warm-up.
#   bench/sweep.sh [POLYDEM] [N ...]      defaults: build/polydem, 1000 4500 16000 64000
# The best repetition's stage table of every run goes to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
polydem=${1:-build/polydem}
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(1000 4500 16000 64000)
# One file per date and commit, so that a file's rows all come from one build.
out=bench/results/sweep-$(date +%Y-%m-%d)-$(git rev-parse --short HEAD 2>/dev/null || echo unknown).csv
[ -f "$out" ] || echo "shape,particles,threads,steps,contacts_per_particle,particle_steps_per_second,best_particle_steps_per_second,peak_bytes_per_particle,cores,cpu" > "$out"
work=$(mktemp -d /tmp/polydem-sweep.XXXXXX)
trap 'rm -rf "$work"' EXIT
for shape in heptagon disc; do
  for n in "${sizes[@]}"; do
    # One warm-up (0.5 s simulated, on every core), saved; both thread counts are timed from it.
    "$polydem" bench --shape "$shape" --particles "$n" --steps 1 --repeat 1 --save "$work/$shape-$n" > /dev/null 2>&1
    for threads in 1 2; do
      json=$("$polydem" bench --from "$work/$shape-$n" --threads "$threads" --steps 1000 --repeat 3)
      row=$(/usr/bin/python3 -c 'import json,sys; j=json.load(sys.stdin); print(",".join(str(j[k]) for k in ["shape","particles","threads","steps","contacts_per_particle","particle_steps_per_second","best_particle_steps_per_second","peak_bytes_per_particle","cores"]) + ",\"" + j["cpu"] + "\"")' <<< "$json")
      echo "$row" | tee -a "$out"
    done
  done
done
