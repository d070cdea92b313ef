#!/usr/bin/env bash
# The cross step of CI (called by test.sh after the host build and tests). Per target
# architecture (Debian name, its preset and build folder):
#   arm64 -> robot-aarch64 (build/robot-aarch64), then armhf -> robot-armhf (build/robot-armhf):
#   1. prepares the target libraries (toolchain/setup-cross.sh ARCH);
#   2. builds trot-firmware and its unit tests for the target (cmake --build --preset PRESET);
#   3. runs the unit tests under qemu-user (ctest -L unit) and records the result in
#      <build>/test-results, which `trot deploy` checks (`--build-dir build/robot-armhf` for armhf);
#   4. makes the Debian package (trot_<version>_<arch>.deb) and shows its control data;
#   5. arm64 only: runs the deploy test against a stand-in robot and the hardware-in-the-loop test
#      (ctest -L 'deploy|hil'): needs the host `trot` (build/host/bin/trot, or TROT_HOST_BIN=<folder>)
#      and openssh-server and rsync, which it installs when missing.
# A failed step of one architecture fails the script: a build or packaging error at once, failed
# unit tests after every architecture has been built, tested and packaged (exit status 1).
# TROT_SKIP_CROSS=1 skips all of it (prints that it did). TROT_JOBS sets the build's -j.
# TROT_CROSS_ARCHS="arm64 armhf" (the default) chooses the architectures and their order, e.g.
# TROT_CROSS_ARCHS=armhf runs only the armhf steps (1-4), TROT_CROSS_ARCHS=arm64 only the aarch64 ones.
# TROT_CROSS_TEST_EXCLUDE=REGEX leaves unit tests out (ctest -E), recorded in test-results.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [[ "${TROT_SKIP_CROSS:-0}" == "1" ]]; then
  echo "cross-test: skipped (TROT_SKIP_CROSS=1)"
  exit 0
fi
read -r -a archs <<<"${TROT_CROSS_ARCHS:-arm64 armhf}"
jobs="${TROT_JOBS:-$(nproc)}"
t0=$(date +%s)
stamp() { echo "cross-test: $1 ($(( $(date +%s) - t0 )) s)"; }
failures=()

# The deploy test's tools (arm64 runs it).
install_deploy_tools() {
  local deploy_packages=(openssh-server rsync) missing=() pkg
  for pkg in "${deploy_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  if [[ ${#missing[@]} -gt 0 ]]; then
    local sudo_cmd=()
    [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
    echo "cross-test: installing ${missing[*]}"
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

# cross_target ARCH: steps 1-5 for one Debian architecture (arm64 or armhf).
cross_target() {
  local arch="$1" name preset deploy_tests=0
  case "$arch" in
    arm64) name=aarch64; preset=robot-aarch64; deploy_tests=1 ;;
    armhf) name=armhf; preset=robot-armhf ;;
    *) echo "cross-test: unknown architecture '$arch' in TROT_CROSS_ARCHS (use arm64 and/or armhf)" >&2; exit 2 ;;
  esac
  local build="build/$preset"

  "$root/toolchain/setup-cross.sh" "$arch"
  [[ $deploy_tests -eq 1 ]] && install_deploy_tools
  stamp "$name set-up done"

  if [[ ! -f "$build/build.ninja" ]]; then
    cmake --preset "$preset" >/dev/null
  fi
  cmake --build --preset "$preset" -j "$jobs"
  stamp "$name build done"

  # Unit tests under qemu; the record names the commit the firmware was built from.
  local commit rc failed total result
  commit="$(sed -n 's/.*gitCommit() { return "\([^"]*\)".*/\1/p' "$build/toolchain/version.cpp")"
  local exclude=()
  [[ -n "${TROT_CROSS_TEST_EXCLUDE:-}" ]] && exclude=(-E "$TROT_CROSS_TEST_EXCLUDE")
  set +e
  ctest --test-dir "$build" -L unit "${exclude[@]}" -j "$jobs" --output-on-failure --timeout 900 | tee "$build/unit-tests.log"
  rc=${PIPESTATUS[0]}
  set -e
  failed="$(sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\1/p' "$build/unit-tests.log")"
  total="$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$build/unit-tests.log")"
  result=passed
  [[ $rc -ne 0 ]] && result=failed
  printf 'result=%s\ncommit=%s\ntests=%s\nfailed=%s\nexcluded=%s\ndate=%s\n' "$result" "$commit" "${total:-0}" \
    "${failed:-?}" "${TROT_CROSS_TEST_EXCLUDE:-}" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" >"$build/test-results"
  stamp "$name unit tests under qemu: $result"
  # Packaging and deploy still run after failed unit tests (the record makes deploy refuse the
  # build); the script's exit status reports the failure at the end.
  [[ $rc -ne 0 ]] && failures+=("$name unit tests under qemu (see $build/unit-tests.log)")

  cmake --build --preset "$preset" --target package
  local deb
  deb="$(ls -t "$build"/trot_*.deb | head -1)"
  echo "cross-test: $deb ($(stat -c %s "$deb") bytes); firmware $(stat -c %s "$build/bin/trot-firmware") bytes"
  dpkg-deb --info "$deb"
  local deb_arch
  deb_arch="$(dpkg-deb -f "$deb" Architecture)"
  if [[ "$deb_arch" != "$arch" ]]; then
    echo "cross-test: FAILED: $deb has Architecture: $deb_arch, expected $arch" >&2
    exit 1
  fi
  # The package step rebuilds what changed since the tests (in a shared work tree: others'
  # commits); `trot deploy` then refuses the package, whose commit the record does not name.
  local deb_commit
  deb_commit="$(dpkg-deb -f "$deb" Version | sed -n 's/.*\.g\([0-9a-f]*\)\(\.dirty\)\{0,1\}$/\1/p')"
  [[ "$(dpkg-deb -f "$deb" Version)" == *.dirty ]] && deb_commit+="-dirty"
  if [[ "$deb_commit" != "$commit" ]]; then
    echo "cross-test: warning: $deb is commit $deb_commit, the unit tests ran on $commit (trot deploy will refuse it)" >&2
  fi
  stamp "$name package done"

  if [[ $deploy_tests -eq 1 ]]; then
    ctest --test-dir "$build" -L 'deploy|hil' --output-on-failure --timeout 900
    stamp "$name deploy and hardware-in-the-loop tests done"
  fi
}

for arch in "${archs[@]}"; do
  cross_target "$arch"
done
if [[ ${#failures[@]} -gt 0 ]]; then
  for f in "${failures[@]}"; do echo "cross-test: FAILED: $f" >&2; done
  exit 1
fi
echo "cross-test: ${archs[*]} passed"
