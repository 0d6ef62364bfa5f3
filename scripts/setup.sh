#!/usr/bin/env bash
# Installs the Debian 12 packages bondc needs. Idempotent: packages already
# present are left alone and nothing is downloaded when all are there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  clang-14 libclang-14-dev llvm-14-dev libclang-rt-14-dev
  libeigen3-dev libfmt-dev libsundials-dev libsimbody-dev liburdfdom-dev
  libginac-dev liborocos-kdl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev libopenmpi-dev openmpi-bin graphviz python3 python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing Debian packages: ${missing[*]}" >&2
  echo "setup: run as root (or: sudo $0) to install them" >&2
  exit 1
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
