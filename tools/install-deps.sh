#!/usr/bin/env bash
# Install, with apt, only the Debian packages this project needs that are missing.
# Idempotent: a second run installs nothing and exits 0.
# slurm-wlm (slurmctld, slurmd, the client commands) and munge: the cluster test starts its own
# single-node Slurm from them (tests/cluster/local_slurm.sh); `make sweep SCHEDULER=slurm` needs
# only the client commands of the cluster it submits to.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config clang-format
  libeigen3-dev libceres-dev libsuitesparse-dev libboost-dev coinor-libipopt-dev libcgal-dev
  libassimp-dev
  libyaml-cpp-dev libfftw3-dev libcli11-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libssl-dev zlib1g-dev
  python3-vtk9 python3-numpy python3-matplotlib python3-yaml
  slurm-wlm munge
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
