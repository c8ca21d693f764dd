#!/usr/bin/env bash
# Installs every Debian package the project needs, and nothing when all are there.
# Idempotent: a second run only queries dpkg (well under a second).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libgmsh-dev gmsh libassimp-dev libcgal-dev libeigen3-dev
  libfftw3-dev libfftw3-mpi-dev libsuitesparse-dev nlohmann-json3-dev
  libcli11-dev libspdlog-dev libfmt-dev libvtk9-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  occt-misc python3-numpy python3-matplotlib
)

# One dpkg-query for all packages: prints "name status" for each installed one.
mapfile -t installed < <(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null |
                         awk '$NF == "installed" {print $1}')
missing=()
for p in "${packages[@]}"; do
  [[ " ${installed[*]} " == *" $p "* ]] || missing+=("$p")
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
$sudo apt-get install -y -qq "${missing[@]}"
