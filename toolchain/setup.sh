#!/usr/bin/env bash
# Installs every Debian package splkit needs to build, test and check (DESIGN.md, "Dependencies").
# Idempotent: packages already present are not touched and apt is not even asked to update its lists.
# Uses sudo only when not root.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build clang clang-format clang-tidy libclang-rt-14-dev git pkg-config
  # libraries (DESIGN.md)
  libeigen3-dev libopencv-dev libbullet-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
  libcli11-dev libmsgpack-cxx-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=()
if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
