#!/usr/bin/env bash
# Installs the Debian 12 packages polydem needs: the build and test tools, and the peer codes the
# validation compares with (YADE, LIGGGHTS, LAMMPS). The README's first quick-start command;
# .ci/run calls it too. Run it as root, or as a user with sudo (it then calls sudo itself):
#   scripts/install_debian_packages.sh        (as root, or as a user: it calls sudo itself)
set -euo pipefail
AS_ROOT=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install_debian_packages: not root and no sudo: run it as root" >&2; exit 1; }
  AS_ROOT=(sudo)
  # sudo resets the environment: pass DEBIAN_FRONTEND on when the caller set it (.ci/run does).
  [ -z "${DEBIAN_FRONTEND:-}" ] || AS_ROOT+=(env "DEBIAN_FRONTEND=$DEBIAN_FRONTEND")
fi
"${AS_ROOT[@]}" apt-get update -q
"${AS_ROOT[@]}" apt-get install -y -q cmake ninja-build g++ libeigen3-dev libcgal-dev libboost-thread-dev libgtest-dev libvtk9-dev python3-numpy python3-matplotlib \
  pybind11-dev python3-dev python3-pytest
# The peer codes the validation tests run (without recommends: liggghts recommends paraview).
"${AS_ROOT[@]}" apt-get install -y -q --no-install-recommends yade liggghts lammps
