#!/usr/bin/env bash
# Coverage-guided fuzzing: builds the libFuzzer targets (preset host-fuzz: clang, AddressSanitizer
# and UndefinedBehaviorSanitizer, every library instrumented for coverage) and runs each for
# SECONDS (default 60) from its corpus in the tree (tests/fuzz/corpus/<name>/, read only; new
# inputs go to build/host-fuzz/fuzz-runs/corpus/<name>/). One line per target: executions,
# executions per second, coverage (edges), features and the corpus it ended with. A crash stops
# nothing but fails the run (exit 1); its input and log are in build/host-fuzz/fuzz-runs/.
# Usage: toolchain/fuzz.sh [SECONDS] [TARGET...]   (TARGET: gamecontroller, bridge, ...)
set -euo pipefail
seconds="${1:-60}"
shift || true
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="${TROT_JOBS:-$(nproc)}"
[[ -f build/host-fuzz/build.ninja ]] || cmake --preset host-fuzz >/dev/null
cmake --build --preset host-fuzz -j "$jobs"
out=build/host-fuzz/fuzz-runs
mkdir -p "$out"
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  for bin in build/host-fuzz/bin/fuzz_*; do targets+=("${bin##*/fuzz_}"); done
fi
status=0
printf '%-16s %12s %9s %10s %8s %10s\n' target executions exec/s cov-edges features corpus
for name in "${targets[@]}"; do
  mkdir -p "$out/corpus/$name"
  log="$out/$name.log"
  if ! (cd "$out" && "$root/build/host-fuzz/bin/fuzz_$name" -max_total_time="$seconds" -print_final_stats=1 \
        -rss_limit_mb=2048 "corpus/$name" "$root/tests/fuzz/corpus/$name") >"$log" 2>&1; then
    echo "fuzz: $name FAILED (see $log)"
    status=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *\([0-9]*\).*/\1/p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *\([0-9]*\).*/\1/p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<<"$last")
  printf '%-16s %12s %9s %10s %8s %10s\n' "$name" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}"
done
exit "$status"
