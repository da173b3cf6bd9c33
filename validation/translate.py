#!/usr/bin/python3
"""The back end of `polydem export --to CODE`: model.json -> that code's deck, in one directory.

    translate.py --to lammps|liggghts|yade [--processes P] [--polygons disc|body|clump [--spheres N]] MODEL.json DIR

Prints the command that runs the deck (from DIR). The translators live in translators/CODE.py;
validation/run uses the same functions, so what a user exports is what the suites validate.
"""
import argparse
import json
import pathlib
import shlex
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from translators import load  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--to", required=True, choices=["lammps", "liggghts", "yade"])
    parser.add_argument("--processes", type=int, default=1, help="MPI ranks (LAMMPS, LIGGGHTS) or threads (YADE)")
    parser.add_argument("--polygons", choices=["disc", "body", "clump"], default="disc",
                        help="polygons as equal-area discs (every code), body/rounded/polygon (LAMMPS), or rigid "
                             "clumps of --spheres discs (LAMMPS, YADE, LIGGGHTS)")
    parser.add_argument("--spheres", type=int, default=12, help="discs per clump (--polygons clump)")
    parser.add_argument("model")
    parser.add_argument("dir")
    args = parser.parse_args()
    model = json.loads(pathlib.Path(args.model).read_text())
    if model.get("format") != "polydem-model" or model.get("version") != 1:
        sys.exit(f"translate.py: {args.model} is not a polydem model, version 1")
    if args.polygons == "body" and args.to != "lammps":
        sys.exit("translate.py: --polygons body is LAMMPS's")
    if args.polygons == "clump" and args.to not in ("lammps", "yade", "liggghts"):
        sys.exit("translate.py: --polygons clump is written for LAMMPS, YADE and LIGGGHTS")
    extra = {}
    if args.polygons != "disc":
        extra["polygons"] = args.polygons
    if args.polygons == "clump":
        extra["spheres"] = args.spheres
    argv = load(args.to).write_deck(model, pathlib.Path(args.dir), args.processes, **extra)
    print(f"{args.to} deck written to {args.dir}/; run it with:\n  cd {shlex.quote(args.dir)} && "
          + " ".join(shlex.quote(a) for a in argv))


if __name__ == "__main__":
    main()
