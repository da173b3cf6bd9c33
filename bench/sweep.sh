#!/usr/bin/env bash
# Throughput sweep: heptagons and discs, N = 1k, 4.5k, 16k, 64k, 1 and 2 threads, with
# `polydem bench` (dense settled packing, 67 rows deep from 4500 up, warmed up once and saved).
#   bench/sweep.sh [POLYDEM] [N ...]      defaults: build/polydem, 1000 4500 16000 64000
#   ROUNDS=R bench/sweep.sh ...           rounds (default 3)
#   PIN=C bench/sweep.sh ...              the core one-thread runs are pinned to (default 0;
#                                         PIN=none leaves them to the scheduler)
#   SWEEP_CSV=F bench/sweep.sh ...        appends to F instead
# This machine's speed drifts by up to 1.5x between spells of minutes, so the configurations
# are interleaved: every round times each (shape, N, threads) once, 3 repetitions of 1000 steps,
# and a configuration's figure is the median over the rounds of each round's median. The ratios
# the goals are stated in (two threads over one, the cost per particle-step from 1k to 64k)
# thus compare runs made minutes apart, not a sweep's start with its end. One-thread runs are
# pinned to one core (taskset), since this virtual machine's two cores can run a quarter apart
# for minutes (bench/cores.sh): the cost ratio between sizes then compares runs on one core, and
# two threads over one is the shared rate over that core's, as cores.sh states it.
# Appends to bench/results/sweep-<date>-<commit>.csv with the peak resident memory per particle,
# the machine's core count and CPU, and prints those ratios. The best repetition's stage table
# of every run goes to stderr. 3 rounds and the warm-ups took 19 minutes on 2 cores (2026-12-14,
# commit b9ac141); 2 rounds took 17 minutes (2026-12-20, 4e76477), and 8 inside bench/goals.sh
# three hours later (afd4b7c).
set -euo pipefail
cd "$(dirname "$0")/.."
polydem=${1:-build/polydem}
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(1000 4500 16000 64000)
rounds=${ROUNDS:-3}
pin=${PIN:-0}
pin_prefix=()
if [ "$pin" != none ]; then
  command -v taskset > /dev/null || { echo "sweep.sh: PIN needs taskset (Debian package util-linux), or PIN=none" >&2; exit 1; }
  [[ "$pin" =~ ^[0-9]+$ ]] && [ "$pin" -lt "$(nproc)" ] ||
    { echo "sweep.sh: PIN=$pin: not a core of this machine (0 to $(($(nproc) - 1)), or none)" >&2; exit 1; }
  pin_prefix=(taskset -c "$pin")
fi
[ -x "$polydem" ] || { echo "sweep.sh: $polydem: no such program (build first, or pass its path)" >&2; exit 1; }
# One file per date and commit, so that a file's rows all come from one build (SWEEP_CSV=F: F;
# bench/goals.sh names it before it starts, so that a run past midnight finds its rows).
out=${SWEEP_CSV:-bench/results/sweep-$(date +%Y-%m-%d)-$(git rev-parse --short HEAD 2>/dev/null || echo unknown).csv}
# The CSV's columns. steps_alone: of a run's steps (warm-up and timed), those its sharing policy
# ran on one thread, the median over the rounds (nearly all of them where one thread is faster).
fields=shape,particles,threads,steps,rounds,contacts_per_particle,particle_steps_per_second,best_particle_steps_per_second,peak_bytes_per_particle,cores,cpu,pinned_to,simd,steps_alone
if [ -f "$out" ] && [ "$(head -1 "$out")" != "$fields" ]; then
  echo "sweep.sh: $out has other columns (an older sweep.sh wrote it): move it aside, or give SWEEP_CSV=another file" >&2
  exit 1
fi
work=$(mktemp -d /tmp/polydem-sweep.XXXXXX)
trap 'rm -rf "$work"' EXIT
for shape in heptagon disc; do
  for n in "${sizes[@]}"; do
    # One warm-up (0.5 s simulated, on every core), saved; every round is timed from it.
    echo "sweep: warming up $n ${shape}s" >&2
    "$polydem" bench --shape "$shape" --particles "$n" --steps 1 --repeat 1 --save "$work/$shape-$n" > /dev/null 2>&1
  done
done
for round in $(seq "$rounds"); do
  for shape in heptagon disc; do
    for n in "${sizes[@]}"; do
      for threads in 1 2; do
        echo "sweep: round $round of $rounds, $n ${shape}s, $threads thread(s)" >&2
        # One JSON object per line, for the summary below. Written to a file first and read
        # after the run, so that no Python starts beside it: one did, taking a core while the
        # run's sharing policy timed its first steps (engine/sched/sharing_policy.hpp).
        prefix=()
        [ "$threads" -eq 1 ] && prefix=("${pin_prefix[@]}")
        "${prefix[@]}" "$polydem" bench --from "$work/$shape-$n" --threads "$threads" --steps 1000 --repeat 3 > "$work/run.json"
        /usr/bin/python3 -c 'import json,sys; print(json.dumps(json.load(sys.stdin)))' < "$work/run.json" >> "$work/runs.jsonl"
      done
    done
  done
done
/usr/bin/python3 - "$work/runs.jsonl" "$out" "$rounds" "$pin" "$fields" <<'EOF'
import collections, csv, json, os, statistics, sys
runs_path, out_path, rounds, pin, fields = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5].split(",")
runs = collections.defaultdict(list)
order = []
for line in open(runs_path):
    j = json.loads(line)
    key = (j["shape"], j["particles"], j["threads"])
    if key not in runs: order.append(key)
    runs[key].append(j)
new_file = not os.path.exists(out_path)
rate = {}
with open(out_path, "a", newline="") as f:
    w = csv.writer(f)
    if new_file: w.writerow(fields)
    for key in order:
        js = runs[key]
        rate[key] = statistics.median(j["particle_steps_per_second"] for j in js)
        first = js[0]
        row = [first["shape"], first["particles"], first["threads"], first["steps"], len(js),
               first["contacts_per_particle"], rate[key], max(j["best_particle_steps_per_second"] for j in js),
               max(j["peak_bytes_per_particle"] for j in js), first["cores"], first["cpu"],
               pin if first["threads"] == 1 else "none", first.get("simd", ""),
               f'{statistics.median(j.get("steps_alone", 0) for j in js):g}']
        w.writerow(row)
        print(",".join(str(x) for x in row))
print(f"\nsweep: {out_path}, medians of {rounds} interleaved rounds (M particle-steps/s)")
for shape in sorted({k[0] for k in order}):
    sizes = sorted({k[1] for k in order if k[0] == shape})
    for n in sizes:
        one, two = rate.get((shape, n, 1)), rate.get((shape, n, 2))
        if one and two:
            alone = [j.get("steps_alone", 0) for j in runs[(shape, n, 2)]]
            print(f"  {shape} {n}: 1 thread {one / 1e6:.2f}, 2 threads {two / 1e6:.2f}, 2 / 1 = {two / one:.2f}"
                  f" (steps alone on 2 threads: {', '.join(str(a) for a in alone)})")
    for threads in (1, 2):
        r = [rate[(shape, n, threads)] for n in sizes if (shape, n, threads) in rate]
        if len(r) > 1:
            print(f"  {shape}, {threads} thread(s): cost per particle-step, slowest size over fastest: "
                  f"{max(r) / min(r):.2f} (goal: under 1.20)")
EOF
