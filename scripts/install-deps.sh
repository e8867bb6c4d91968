#!/usr/bin/env bash
# Installs the Debian 12 packages limner needs to build, test and benchmark.
# Idempotent: only missing packages are installed; a stamp skips the check on re-runs.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libembree-dev libosd-dev libtinygltf-dev libassimp-dev libopenimageio-dev openimageio-tools
  libtbb-dev libeigen3-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg libcpp-httplib-dev
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "limner: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
