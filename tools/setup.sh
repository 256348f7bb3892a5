#!/usr/bin/env bash
# Installs the Debian 12 packages autoscan needs to build and test, only those missing
# (slurm-wlm and munge: `experiment run --slurm` and its test on a one-node cluster;
# python3-matplotlib: `experiment report`'s plots; libnlopt-dev: `autoscan tune`'s optimiser).
# Runs apt-get update at most once. Needs root (or sudo) when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libbullet-dev liburdfdom-dev libtinyxml-dev libassimp-dev libeigen3-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libpng-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  libqhull-dev libnanoflann-dev libgdal-dev libsdformat-dev libembree-dev liboctomap-dev libpolyclipping-dev
  libpcl-dev libnlopt-dev
  slurm-wlm munge
  python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "autoscan setup: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "autoscan setup: need root to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
