#!/usr/bin/env bash
# Installs every Debian package the host build and tests need. Idempotent: packages already
# present are skipped, so a second run touches nothing. Uses sudo only when not root.
# Usage: toolchain/install-deps.sh [--cross]   (--cross also adds the cross compilers and qemu)
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git clang
  libeigen3-dev libopencv-dev liblua5.4-dev lua5.4 lua-check
  libgtest-dev libgmock-dev libbenchmark-dev
  libbox2d-dev libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev libfftw3-dev
  libcpp-httplib-dev chromium chromium-driver
  xvfb xauth
  slurm-wlm munge
)
if [[ "${1:-}" == "--cross" ]]; then
  packages+=(g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user)
fi

missing=()
for pkg in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  sudo_cmd=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
