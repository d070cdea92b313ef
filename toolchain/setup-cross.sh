#!/usr/bin/env bash
# Prepares the target's libraries for a cross build, from Debian's own arm64/armhf packages.
#
#   toolchain/setup-cross.sh [arm64|armhf]...      (default: arm64)
#
# What it does, per architecture:
#   1. installs the host tools (toolchain/install-deps.sh --cross: the Debian cross compilers
#      g++-aarch64-linux-gnu and g++-arm-linux-gnueabihf, and qemu-user);
#   2. `dpkg --add-architecture ARCH` and `apt-get update`, so apt knows the target's packages;
#   3. downloads exactly the target -dev packages listed below (`apt-get download PKG:ARCH`)
#      and unpacks them (`dpkg -x`) into build/sysroot-ARCH, a sysroot folder with Debian's
#      multiarch layout (usr/lib/<triplet>, usr/include, usr/lib/<triplet>/pkgconfig).
#
# Why a sysroot folder rather than `apt-get install PKG:arm64` into the host: on bookworm
# libyaml-cpp-dev is not Multi-Arch: same, so installing libyaml-cpp-dev:arm64 removes the
# host's libyaml-cpp-dev (and breaks the host build); and libc6:arm64 must have the same version
# as the host's libc6, so it can force an upgrade of the host C library. The folder keeps the
# host's package state untouched (no :arm64 package is ever installed); the C and C++ runtime
# come from the cross compiler's own libc6-dev-arm64-cross (/usr/aarch64-linux-gnu).
#
# Idempotent: the folder carries a stamp of the package names and versions it was made from; a
# second run with the same candidates downloads nothing. Uses sudo only when not root.
# Set TROT_SYSROOT_DIR to put the folders elsewhere (default: <repo>/build).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sysroot_base="${TROT_SYSROOT_DIR:-$root/build}"

# Target packages: the robot build's libraries (yaml-cpp, spdlog, fmt, Lua 5.4, FFTW's
# single-precision library for the whistle detector, GoogleTest and GoogleMock for the target's
# unit tests) with their runtime libraries, and the arch-all
# header-only ones (Eigen, CLI11, nlohmann-json) so the sysroot is complete on its own.
target_packages=(
  libyaml-cpp-dev libyaml-cpp0.7
  libspdlog-dev libspdlog1.10
  libfmt-dev libfmt9
  liblua5.4-dev liblua5.4-0
  libfftw3-dev libfftw3-single3
  libgtest-dev libgmock-dev
)
all_packages=(libeigen3-dev libcli11-dev nlohmann-json3-dev)

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  sudo_cmd=(sudo)
fi

arches=("$@")
[[ ${#arches[@]} -eq 0 ]] && arches=(arm64)
for arch in "${arches[@]}"; do
  case "$arch" in
    arm64) ;;
    armhf) ;;
    *) echo "setup-cross: unknown architecture '$arch' (use arm64 or armhf)" >&2; exit 2 ;;
  esac
done

"$root/toolchain/install-deps.sh" --cross

need_update=0
for arch in "${arches[@]}"; do
  if ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
    echo "setup-cross: dpkg --add-architecture $arch"
    "${sudo_cmd[@]}" dpkg --add-architecture "$arch"
    need_update=1
  fi
  # apt has no candidate for the target until its package lists are fetched.
  if ! apt-cache show "libyaml-cpp-dev:$arch" >/dev/null 2>&1; then
    need_update=1
  fi
done
if [[ $need_update -eq 1 ]]; then
  echo "setup-cross: apt-get update"
  "${sudo_cmd[@]}" apt-get update -qq
fi

candidates() {  # candidates PKG... -> "PKG=VERSION" lines, one apt-cache call (it is slow)
  apt-cache policy "$@" | awk '/^[^ ]/ {name = $1; sub(/:$/, "", name)} /^  Candidate:/ {print name "=" $2}'
}

for arch in "${arches[@]}"; do
  sysroot="$sysroot_base/sysroot-$arch"
  specs=()
  for pkg in "${target_packages[@]}"; do specs+=("$pkg:$arch"); done
  for pkg in "${all_packages[@]}"; do specs+=("$pkg"); done
  stamp_text="$(candidates "${specs[@]}")"$'\n'
  for spec in "${specs[@]}"; do
    line="$(grep -m1 "^${spec%:$arch}\(:$arch\)\?=" <<<"$stamp_text" || true)"
    if [[ -z "$line" || "${line#*=}" == "(none)" ]]; then
      echo "setup-cross: no candidate for $spec (is the $arch architecture in apt's sources?)" >&2
      exit 1
    fi
  done
  if [[ -f "$sysroot/.trot-sysroot" ]] && [[ "$(cat "$sysroot/.trot-sysroot")" == "${stamp_text%$'\n'}" ]]; then
    echo "setup-cross: $sysroot is up to date (${#specs[@]} packages)"
    continue
  fi
  echo "setup-cross: making $sysroot from: ${specs[*]}"
  debs="$sysroot_base/sysroot-$arch.debs"
  rm -rf "$sysroot" "$debs"
  mkdir -p "$debs" "$sysroot"
  # apt-get download runs as the _apt user when root; let it write into the folder.
  chmod 0777 "$debs"
  (cd "$debs" && apt-get download -qq "${specs[@]}")
  for deb in "$debs"/*.deb; do
    dpkg -x "$deb" "$sysroot"
  done
  # Absolute symlinks (e.g. a -dev .so pointing to /usr/lib/...) must point into the sysroot.
  while IFS= read -r -d '' link; do
    target="$(readlink "$link")"
    if [[ "$target" == /* ]]; then
      ln -sfn "$sysroot$target" "$link"
    fi
  done < <(find "$sysroot" -type l -print0)
  rm -rf "$debs"
  printf '%s' "${stamp_text%$'\n'}" >"$sysroot/.trot-sysroot"
  echo "setup-cross: $sysroot ready ($(du -sh "$sysroot" | cut -f1))"
done
