#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang-14, ASan and UBSan in build-fuzz and
# runs each for SECONDS (default 10), one after the other, seeded from tests/fuzz/seeds/NAME/.
# The corpus grows in build-fuzz/fuzz-corpus/NAME; crashing inputs land in
# build-fuzz/fuzz-findings/NAME/ (add each as a regression test). Prints one line per harness:
# executions, coverage (libFuzzer's cov:) and findings; exits 1 when anything was found.
#   bash scripts/fuzz.sh [SECONDS] [NAME...]     NAME: only these harnesses (e.g. recording)
# Environment: TCAP_FUZZ_JOBS build parallelism (default nproc); TCAP_FUZZ_PARALLEL harnesses
# run at a time (default 1; a 10-minute round of every harness on 2 cores: 2).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-10}"
shift || true
build=build-fuzz
if [ ! -f "$build/CMakeCache.txt" ]; then
  # -O1 without NDEBUG: assertions stay on, which is what a fuzzer should hit.
  cmake -S . -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1" -DCMAKE_C_FLAGS_RELEASE="-O1" \
    -DTCAP_FUZZ=ON -DTCAP_BUILD_TESTS=OFF >/dev/null
fi
build_start=$(date +%s)
cmake --build "$build" --target tcap_fuzzers --parallel "${TCAP_FUZZ_JOBS:-$(nproc)}"
echo "fuzz: harnesses built in $(( $(date +%s) - build_start )) s"

names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for bin in "$build"/bin/fuzz_*; do names+=("$(basename "$bin" | sed 's/^fuzz_//')"); done
fi
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# One harness: its run, then its line of the table (into $build/fuzz-logs/NAME.line).
run_one() {
  local name=$1 corpus="$build/fuzz-corpus/$1" findings="$build/fuzz-findings/$1" log="$build/fuzz-logs/$1.log"
  mkdir -p "$corpus" "$findings" "$(dirname "$log")"
  local seeds=()
  [ -d "tests/fuzz/seeds/$name" ] && seeds=("tests/fuzz/seeds/$name")
  # -timeout: an input taking 10 s is a hang; -rss_limit_mb: 2 GiB is an out-of-memory.
  "$build/bin/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$corpus" "${seeds[@]}" >"$log" 2>&1 || true
  local execs cov found
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | sed 's/cov: //')
  found=$(find "$findings" -type f | wc -l)
  printf '%-22s %12s %8s %9s\n' "$name" "${execs:-?}" "${cov:-?}" "$found" > "$build/fuzz-logs/$name.line"
}
parallel=${TCAP_FUZZ_PARALLEL:-1}
for name in "${names[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
  run_one "$name" &
done
wait
status=0
printf '%-22s %12s %8s %9s\n' harness executions cov findings
for name in "${names[@]}"; do
  cat "$build/fuzz-logs/$name.line"
  log="$build/fuzz-logs/$name.log"
  if [ -n "$(find "$build/fuzz-findings/$name" -type f)" ] || ! grep -q '^stat::number_of_executed_units' "$log"; then
    status=1
    echo "fuzz: $name: see $log and $build/fuzz-findings/$name/" >&2
  fi
done
exit $status
