#!/usr/bin/env python3
"""Mutation check of the contact laws and integrators: each mutant must make a unit test fail.

    tests/mutants/run_mutants.py [--list tests/mutants/laws.txt] [--work DIR] [--filter GTEST_FILTER]
                                 [--only SUBSTRING]

Copies the source tree (the files git knows, committed or not) to WORK/src, builds it once in
WORK/build (Release, Ninja), then for each mutant of the list: writes it, rebuilds the unit-test
program, runs it with the gtest filter, and puts the file back. A mutant is `killed` when a test
fails, `SURVIVED` when every test passes, `stale` when its text is not in the file exactly once,
and `no build` when it does not compile. The table goes to stdout and WORK/mutants.csv; the exit
status is 0 only if every mutant is killed.

The default filter runs the suites of the laws (about 10 s a mutant, plus its rebuild: 1-3 min,
CGAL's twin includes the area law). `--filter '*'` runs every unit test. WORK is kept between
calls (default /tmp/polydem-mutants), so a second call rebuilds only what changed.
"""
import argparse
import csv
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_FILTER = "OverlapArea*:Hooke*:Gear*:VelocityVerlet*:EveryForceLaw*:HeptagonsInBox*"


def read_mutants(path):
    mutants = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        parts = [p.strip() for p in line.split(" | ")]
        if len(parts) != 4:
            sys.exit(f"{path}:{number}: expected FILE | TEXT | REPLACEMENT | WHAT, got {len(parts)} fields")
        mutants.append(dict(zip(("file", "text", "replacement", "what"), parts), line=number))
    return mutants


def sync_tree(src, dst):
    """Copies the files git lists (tracked and untracked, not ignored), only where they differ,
    so that the build in WORK rebuilds only what changed."""
    listed = subprocess.run(["git", "-C", str(src), "ls-files", "-co", "--exclude-standard", "-z"],
                            check=True, capture_output=True).stdout.decode().split("\0")
    for name in filter(None, listed):
        source = src / name
        if not source.is_file():
            continue
        target = dst / name
        data = source.read_bytes()
        if target.is_file() and target.read_bytes() == data:
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
        target.chmod(source.stat().st_mode)


def build(work, log):
    return subprocess.run(["cmake", "--build", str(work / "build"), "-j2", "--target", "polydem_tests"],
                          stdout=log, stderr=subprocess.STDOUT).returncode == 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--list", type=pathlib.Path, default=ROOT / "tests/mutants/laws.txt")
    parser.add_argument("--work", type=pathlib.Path, default=pathlib.Path("/tmp/polydem-mutants"))
    parser.add_argument("--filter", default=DEFAULT_FILTER)
    parser.add_argument("--only", default="", help="run only the mutants whose WHAT contains this")
    args = parser.parse_args()

    mutants = [m for m in read_mutants(args.list) if args.only in m["what"]]
    work = args.work.resolve()
    src = work / "src"
    sync_tree(ROOT, src)
    log_path = work / "build.log"
    with open(log_path, "w") as log:
        if not (work / "build" / "build.ninja").exists():
            subprocess.run(["cmake", "-S", str(src), "-B", str(work / "build"), "-G", "Ninja",
                            "-DCMAKE_BUILD_TYPE=Release"], check=True, stdout=log, stderr=subprocess.STDOUT)
        if not build(work, log):
            sys.exit(f"the unmutated tree does not build: see {log_path}")
    tests = work / "build" / "tests" / "polydem_tests"
    baseline = subprocess.run([str(tests), f"--gtest_filter={args.filter}"], capture_output=True, text=True)
    if baseline.returncode != 0:
        sys.exit("the unmutated tree fails its tests:\n" + baseline.stdout[-3000:])

    rows = []
    for m in mutants:
        path = src / m["file"]
        original = path.read_text()
        count = original.count(m["text"])
        if count != 1:
            rows.append((m, f"stale ({count} matches)", ""))
        else:
            path.write_text(original.replace(m["text"], m["replacement"]))
            try:
                with open(log_path, "a") as log:
                    built = build(work, log)
                if not built:
                    rows.append((m, "no build", ""))
                else:
                    run = subprocess.run([str(tests), f"--gtest_filter={args.filter}"], capture_output=True,
                                         text=True, timeout=1800)
                    failed = sorted({line.split()[3] for line in run.stdout.splitlines()
                                     if line.startswith("[  FAILED  ]") and "." in line.split()[3]})
                    rows.append((m, "killed" if run.returncode != 0 else "SURVIVED", " ".join(failed)))
            finally:
                path.write_text(original)
        print(f"{rows[-1][1]:<18} {m['what']}  {rows[-1][2]}", flush=True)
    with open(log_path, "a") as log:
        build(work, log)  # leave WORK built as the tree is
    with open(work / "mutants.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["line", "what", "file", "verdict", "failed_tests"])
        for m, verdict, failed in rows:
            writer.writerow([m["line"], m["what"], m["file"], verdict, failed])
    killed = sum(verdict == "killed" for _, verdict, _ in rows)
    print(f"{killed} of {len(rows)} mutants killed (filter {args.filter}); table in {work / 'mutants.csv'}")
    return 0 if killed == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
