#!/usr/bin/env bash
# Installs the Debian 12 packages the testbed needs (only the missing ones; run as root or with
# sudo available). Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  coinor-libipopt-dev libeigen3-dev libboost-dev libsuitesparse-dev
  nlohmann-json3-dev libcli11-dev libyaml-cpp-dev libpugixml-dev libgtest-dev
  sumo sumo-tools libopencv-dev
  python3 python3-yaml clang-format
  slurm-wlm munge parallel chromium
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
