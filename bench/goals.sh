#!/usr/bin/env bash
# The performance issue's goals, measured in one run on this machine, each as a ratio with its
# verdict. Runs bench/sweep.sh (heptagons and discs, 1k to 64k particles, 1 and 2 threads,
# interleaved rounds) and then bench/vs_peers on one thread or rank (discs in polydem,
# LIGGGHTS, LAMMPS and YADE; heptagons in polydem and LAMMPS's body/rounded/polygon), and
# from their figures alone prints and writes bench/results/goals-<date>-<commit>.csv
# (goal,measured,target,met,from). Their raw rows go where those scripts put them
# (bench/results/sweep-<date>-<commit>.csv, bench/results/vs_peers.csv).
#   bench/goals.sh [POLYDEM]       default build/polydem; 11-13 minutes on 2 cores (2026-12-20)
#   ROUNDS=R bench/goals.sh        the sweep's rounds (default 2)
#   SIZES="1000 4500" bench/goals.sh   the sweep's sizes (default 1000 4500 16000 64000; 4500
#                                  must be among them), for a quicker look
# A peer code that is not installed is left out, and its goals say so ("not measured").
set -euo pipefail
cd "$(dirname "$0")/.."
polydem=${1:-build/polydem}
[ -x "$polydem" ] || { echo "goals.sh: $polydem: no such program (build first, or pass its path)" >&2; exit 1; }
polydem=$(realpath "$polydem")  # vs_peers runs it from its scratch directories
[ -x /usr/bin/python3 ] || { echo "goals.sh: needs Debian's /usr/bin/python3" >&2; exit 1; }
sizes=${SIZES:-1000 4500 16000 64000}
[[ " $sizes " == *" 4500 "* ]] || { echo "goals.sh: SIZES=\"$sizes\": the two-thread goal is at 4500, which must be among them" >&2; exit 1; }
stamp=$(date +%Y-%m-%d)-$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
out=bench/results/goals-$stamp.csv
work=$(mktemp -d /tmp/polydem-goals.XXXXXX)
trap 'rm -rf "$work"' EXIT

# The sweep appends to its file for this date and commit: this run's rows are those after the
# lines already there.
sweep_csv=bench/results/sweep-$stamp.csv
before=0
[ -f "$sweep_csv" ] && before=$(wc -l < "$sweep_csv")
echo "goals: the sweep (ROUNDS=${ROUNDS:-2})" >&2
# Its progress lines shown, its stage tables kept in the log.
ROUNDS=${ROUNDS:-2} SWEEP_CSV=$sweep_csv bench/sweep.sh "$polydem" $sizes > "$work/sweep.log" \
  2> >(tee -a "$work/sweep.log" | grep --line-buffered '^sweep:' >&2)
{ head -1 "$sweep_csv"; tail -n +"$((before + 1))" "$sweep_csv" | grep -v '^shape,'; } > "$work/sweep.csv"

codes=polydem
for code in liggghts lmp yade; do
  if command -v "$code" > /dev/null; then
    codes+=,${code/lmp/lammps}
  else
    echo "goals: $code is not installed: its goals are not measured" >&2
  fi
done
echo "goals: the sweep took $((SECONDS / 60)) min; discs in $codes, one thread or rank" >&2
POLYDEM="$polydem" bench/vs_peers --shape disc --threads 1 --codes "$codes" --out "$work/discs.csv" > /dev/null
heptagon_codes=polydem
[[ ,$codes, == *,lammps,* ]] && heptagon_codes+=,lammps
echo "goals: heptagons in $heptagon_codes, one thread or rank" >&2
POLYDEM="$polydem" bench/vs_peers --shape heptagon --threads 1 --codes "$heptagon_codes" --out "$work/heptagons.csv" > /dev/null
for f in discs heptagons; do  # kept with the earlier comparisons
  if [ -f bench/results/vs_peers.csv ]; then tail -n +2 "$work/$f.csv" >> bench/results/vs_peers.csv
  else cp "$work/$f.csv" bench/results/vs_peers.csv; fi
done

/usr/bin/python3 - "$work" "$out" "$sweep_csv" <<'EOF'
import csv, sys
work, out_path, sweep_path = sys.argv[1:4]
sweep = {(r["shape"], int(r["particles"]), int(r["threads"])): r for r in csv.DictReader(open(f"{work}/sweep.csv"))}
peers = {}
for f in ("discs", "heptagons"):
    for r in csv.DictReader(open(f"{work}/{f}.csv")):
        peers[(r["code"], r["shape"])] = float(r["particle_steps_per_second"])
rate = lambda shape, n, t: float(sweep[(shape, n, t)]["particle_steps_per_second"])
rows = []

def goal(name, measured, target, met, source):
    rows.append({"goal": name, "measured": measured, "target": target, "met": met, "from": source})

one, two = rate("heptagon", 4500, 1), rate("heptagon", 4500, 2)
goal("4500 heptagons: two threads over one", f"{two / one:.2f}", ">= 1.9", "yes" if two / one >= 1.9 else "no",
     f"sweep medians {two / 1e6:.2f} M / {one / 1e6:.2f} M")
for shape in ("heptagon", "disc"):
    for t in (1, 2):
        r = {n: rate(shape, n, t) for (s, n, tt) in sweep if s == shape and tt == t}
        fast, slow = max(r, key=r.get), min(r, key=r.get)
        ratio = r[fast] / r[slow]
        sizes = sorted(r)
        goal(f"{shape}s, {t} thread(s): cost per particle-step, slowest size over fastest ({sizes[0]} to {sizes[-1]})",
             f"{ratio:.2f}", "< 1.20", "yes" if ratio < 1.2 else "no",
             f"sweep: {slow} at {r[slow] / 1e6:.2f} M, {fast} at {r[fast] / 1e6:.2f} M")
ours = peers.get(("polydem", "disc"))
for code in ("liggghts", "lammps", "yade"):
    theirs = peers.get((code, "disc"))
    if theirs is None:
        goal(f"discs, one thread: polydem over {code}", "not measured", ">= 2", "", f"{code} not installed")
        continue
    goal(f"discs, one thread: polydem over {code}", f"{ours / theirs:.2f}", ">= 2", "yes" if ours / theirs >= 2 else "no",
         f"vs_peers {ours / 1e6:.2f} M / {theirs / 1e6:.2f} M")
hept, lammps = peers.get(("polydem", "heptagon")), peers.get(("lammps", "heptagon"))
if lammps is None:
    goal("heptagons, one thread: polydem over LAMMPS body/rounded/polygon", "not measured", ">= 5", "", "lmp not installed")
else:
    goal("heptagons, one thread: polydem over LAMMPS body/rounded/polygon", f"{hept / lammps:.2f}", ">= 5",
         "yes" if hept / lammps >= 5 else "no", f"vs_peers {hept / 1e6:.2f} M / {lammps / 1e6:.3f} M")
discs = {c: peers[(c, "disc")] for c in ("liggghts", "lammps", "yade") if (c, "disc") in peers}
if discs:
    fastest = max(discs, key=discs.get)
    goal("the far line: polydem's heptagons over the fastest peer's discs, one thread", f"{hept / discs[fastest]:.2f}",
         ">= 1", "yes" if hept >= discs[fastest] else "no",
         f"vs_peers {hept / 1e6:.2f} M / {fastest} {discs[fastest] / 1e6:.2f} M")
else:
    goal("the far line: polydem's heptagons over the fastest peer's discs, one thread", "not measured", ">= 1", "",
         "no peer installed")
memory = {s: max(float(r["peak_bytes_per_particle"]) for (sh, _, _), r in sweep.items() if sh == s)
          for s in ("heptagon", "disc")}
goal("peak memory per particle, reported", f"heptagons {memory['heptagon'] / 1e3:.1f} kB, discs {memory['disc'] / 1e3:.1f} kB",
     "reported", "yes", f"{sweep_path}, peak_bytes_per_particle")
with open(out_path, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
for r in rows:
    print(f"{r['met'] or '-':3s}  {r['goal']}: {r['measured']} (goal {r['target']}; {r['from']})")
print(f"goals: {out_path}")
EOF
echo "goals: $((SECONDS / 60)) min in all" >&2
