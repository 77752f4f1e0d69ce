#!/usr/bin/env bash
# Installs every Debian package Scincus needs (idempotent), builds it in
# Release, then runs the main demo. Options:
#   --no-demo      stop after the build
#   --build DIR    build folder (default: build)
set -euo pipefail
cd "$(dirname "$0")"
build_dir=build
demo=1
while [ $# -gt 0 ]; do
  case "$1" in
    --no-demo) demo=0 ;;
    --build) build_dir="$2"; shift ;;
    *) echo "setup.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

# slurmctld slurmd slurm-client munge: the single-node Slurm of lua/sweep/tests/
# (sweeps on a cluster, README.md). nlohmann-json3-dev, libcli11-dev: JSON and the command line.
# python3-vtk9: VTK's own readers check the
# VTK files the tests write (interop/tests/read_vtk.py). liblammps-dev, libopenmpi-dev,
# openmpi-bin: the lammps_bed contact plugin (a bed stepped by LAMMPS over MPI processes).
packages=(cmake g++ make pkg-config libbullet-dev libeigen3-dev libyaml-cpp-dev liblua5.4-dev lua5.4
  nlohmann-json3-dev libcli11-dev libimgui-dev libosmesa6-dev libstb-dev libpng-dev libgtest-dev ffmpeg gnuplot-nox
  python3 python3-vtk9 slurmctld slurmd slurm-client munge liblammps-dev libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q -o DPkg::Lock::Timeout=300 "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "$jobs"

if [ "$demo" -eq 1 ]; then
  # The reduced subsurface swim: one start-up cycle and one measured cycle.
  # The first run prepares its bed (minutes on 2 cores) and caches it.
  demo_scene=scenes/subsurface_swim_reduced.yaml
  echo "setup.sh: running the main demo: $demo_scene (about 20 minutes on 2 cores the first time: it pours a bed of ~104k beads)"
  "$build_dir"/scincus run "$demo_scene" --set cycles=2 --out runs/demo
  echo "setup.sh: results in runs/demo (summary.json, series/*.csv)"
  cat runs/demo/summary.json
fi
