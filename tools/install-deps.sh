#!/usr/bin/env bash
# Installs the Debian 12 packages Bebal Studio needs to build, test and run.
# Idempotent: when everything is present it only checks and returns (about a second).
#   tools/install-deps.sh          product + test dependencies
#   tools/install-deps.sh --bench  also the benchmark peer (Enki)
#   tools/install-deps.sh --fuzz   also clang 16, libFuzzer and llvm-symbolizer for tools/fuzz
#   tools/install-deps.sh --mpi    also Open MPI for the MPI build (cmake --preset mpi; docs/cluster.md)
set -euo pipefail
packages=(
  build-essential cmake
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev qt6-svg-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n
  libbox2d-dev libopencv-dev libmuparser-dev libgl-dev
  xvfb xauth imagemagick fonts-dejavu-core
)
for arg in "$@"; do
  case $arg in
    --bench) packages+=(libenki-dev) ;;
    --fuzz) packages+=(clang-16 libclang-rt-16-dev llvm) ;;
    --mpi) packages+=(libopenmpi-dev openmpi-bin) ;;
    *) echo "install-deps: unknown option '$arg' (--bench, --fuzz, --mpi)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y --no-install-recommends "${missing[@]}"
