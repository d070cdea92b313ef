#!/usr/bin/env bash
# The cross step of CI (called by test.sh after the host build and tests):
#   1. prepares the arm64 target libraries (toolchain/setup-cross.sh arm64) and the deploy
#      test's tools (openssh-server, rsync);
#   2. builds trot-firmware and its unit tests for aarch64 (preset robot-aarch64);
#   3. runs the unit tests under qemu-aarch64 (ctest -L unit) and records the result in
#      build/robot-aarch64/test-results, which `trot deploy` checks;
#   4. makes the Debian package (trot_<version>_arm64.deb);
#   5. runs the deploy test against a stand-in robot (ctest -L deploy): needs the host `trot`
#      (build/host/bin/trot, or TROT_HOST_BIN=<folder>).
# TROT_SKIP_CROSS=1 skips all of it (prints that it did). TROT_JOBS sets the build's -j.
# TROT_CROSS_TEST_EXCLUDE=REGEX leaves unit tests out (ctest -E), recorded in test-results.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [[ "${TROT_SKIP_CROSS:-0}" == "1" ]]; then
  echo "cross-test: skipped (TROT_SKIP_CROSS=1)"
  exit 0
fi
preset=robot-aarch64
build="build/$preset"
jobs="${TROT_JOBS:-$(nproc)}"
t0=$(date +%s)
stamp() { echo "cross-test: $1 ($(( $(date +%s) - t0 )) s)"; }

"$root/toolchain/setup-cross.sh" arm64
deploy_packages=(openssh-server rsync)
missing=()
for pkg in "${deploy_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  echo "cross-test: installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
stamp "set-up done"

if [[ ! -f "$build/build.ninja" ]]; then
  cmake --preset "$preset" >/dev/null
fi
cmake --build --preset "$preset" -j "$jobs"
stamp "aarch64 build done"

# Unit tests under qemu; the record names the commit the firmware was built from.
commit="$(sed -n 's/.*gitCommit() { return "\([^"]*\)".*/\1/p' "$build/toolchain/version.cpp")"
set +e
exclude=()
[[ -n "${TROT_CROSS_TEST_EXCLUDE:-}" ]] && exclude=(-E "$TROT_CROSS_TEST_EXCLUDE")
ctest --test-dir "$build" -L unit "${exclude[@]}" -j "$jobs" --output-on-failure --timeout 900 | tee "$build/unit-tests.log"
rc=${PIPESTATUS[0]}
set -e
failed="$(sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\1/p' "$build/unit-tests.log")"
total="$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$build/unit-tests.log")"
result=passed
[[ $rc -ne 0 ]] && result=failed
printf 'result=%s\ncommit=%s\ntests=%s\nfailed=%s\nexcluded=%s\ndate=%s\n' "$result" "$commit" "${total:-0}" \
  "${failed:-?}" "${TROT_CROSS_TEST_EXCLUDE:-}" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" >"$build/test-results"
stamp "aarch64 unit tests under qemu: $result"
# Packaging and deploy still run after failed unit tests (the record makes deploy refuse the
# build); the script's exit status reports the failure at the end.
unit_rc=$rc

cmake --build --preset "$preset" --target package
deb="$(ls -t "$build"/trot_*.deb | head -1)"
echo "cross-test: $deb ($(stat -c %s "$deb") bytes); firmware $(stat -c %s "$build/bin/trot-firmware") bytes"
dpkg-deb --info "$deb"
stamp "package done"

ctest --test-dir "$build" -L 'deploy|hil' --output-on-failure --timeout 900
stamp "deploy and hardware-in-the-loop tests done"
if [[ $unit_rc -ne 0 ]]; then
  echo "cross-test: FAILED: aarch64 unit tests under qemu (see $build/unit-tests.log)" >&2
  exit "$unit_rc"
fi
