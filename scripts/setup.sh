#!/usr/bin/env bash
# Installs every Debian package Eugene needs to build, test and benchmark.
# Non-interactive and idempotent; runs as root or through sudo.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format nlohmann-json3-dev
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
  libfcl-dev libassimp-dev libyaml-cpp-dev
  libopencv-dev
  libompl-dev libboost-filesystem-dev libboost-serialization-dev libboost-system-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  assimp-testmodels
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: installed ${missing[*]}"
