#!/usr/bin/python3
"""validation's freeze_polydem: after it, a run loads nothing of the build tree. The dynamic
loader itself (ldd, under the environment the runs inherit) is the reference: the binary and
every libpolydem library resolve inside the frozen directory, and the copies are other inodes
than the build's, so a relink of build/ cannot rewrite them.
Does not check that a relink during a run is survived (that needs a rebuild beside a run)."""
import os
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "validation"))
from suite import common  # noqa: E402


def main():
    build_binary = common.polydem_binary()
    with tempfile.TemporaryDirectory() as tmp:
        frozen = common.freeze_polydem(pathlib.Path(tmp) / ".bin")
        assert pathlib.Path(os.environ["POLYDEM"]) == frozen == common.polydem_binary(), "POLYDEM points at the copy"
        assert os.stat(frozen).st_ino != os.stat(build_binary).st_ino, "the binary is a copy"
        resolved = [line.split() for line in subprocess.run(["ldd", str(frozen)], capture_output=True, text=True,
                                                            check=True).stdout.splitlines()]
        ours = [words[2] for words in resolved if words and words[0].startswith("libpolydem")]
        assert ours, "the binary loads libpolydem_engine.so"
        for path in ours:
            assert pathlib.Path(path).parent == frozen.parent, f"{path} is loaded from outside the frozen copy"
        version = subprocess.run([str(frozen), "--version"], capture_output=True, text=True, check=True).stdout
        assert version.startswith("polydem"), version
        assert common.freeze_polydem(pathlib.Path(tmp) / "other") == frozen, "once per process"
    print("freeze_polydem: binary and", len(ours), "library(ies) frozen")


if __name__ == "__main__":
    main()
