#!/usr/bin/env bash
# Installs every Debian package Eugene needs to build, test and benchmark
# (Blender converts GLB to FBX and checks exports headless), and the npm
# packages of tools/validate (the Khronos glTF validator and three.js the
# exporter tests run). Non-interactive and idempotent; runs as root or through sudo.
# `scripts/setup.sh --fuzz` also installs clang 19 and its libFuzzer runtime,
# for the EUGENE_FUZZ build (fuzz/).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format nlohmann-json3-dev
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
  libfcl-dev libassimp-dev libyaml-cpp-dev
  liburdfdom-dev libtinyxml2-dev libconsole-bridge-dev
  liborocos-kdl-dev libkdl-parser-dev
  libopencv-dev
  libegl-dev libopengl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libompl-dev libboost-filesystem-dev libboost-serialization-dev libboost-system-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  assimp-testmodels
  nodejs npm
  blender python3-numpy
)
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang-19 libclang-rt-19-dev)
fi

missing=()
for p in "${packages[@]}"; do
  # NodeSource's nodejs bundles npm and conflicts with Debian's npm: working
  # node and npm commands count as installed.
  case "$p" in
    nodejs) command -v node >/dev/null && continue ;;
    npm) command -v npm >/dev/null && continue ;;
  esac
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
else
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo_cmd=(sudo)
  fi

  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  echo "setup: installed ${missing[*]}"
fi

# npm writes node_modules/.package-lock.json on install: newer than the
# committed lock file means the pinned versions are already in place.
validate="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tools/validate"
if [ "$validate/node_modules/.package-lock.json" -nt "$validate/package-lock.json" ]; then
  echo "setup: tools/validate npm packages already installed"
else
  npm ci --prefix "$validate" --no-audit --no-fund --loglevel=error
  echo "setup: installed tools/validate npm packages"
fi
