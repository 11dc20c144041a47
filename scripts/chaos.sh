#!/usr/bin/env bash
# Chaos run against the product's node binaries: fusion and EDGES edges, each on a host of
# its own (a network namespace), at 25 fps for DURATION, while a seeded schedule SIGKILLs
# edges (restarted ~1 s later on the rig's schedule), SIGKILLs fusion (restarted as
# `tcap cluster` does, recording beside its predecessor) and cuts edge links for 1-2 s.
# Then it reports what was done and, per fusion run, the frames accepted and recorded, and
# whether every frame fusion accepted is in a recording. The logic is the test
# ChaosCluster.EveryFrameFusionAcceptedIsRecordedThroughKillsAndCuts; this runs it longer.
#   sudo bash scripts/chaos.sh [DURATION (seconds, or frames as 3000f; default 120)] [EDGES (6)]
# Environment: TCAP_CHAOS_SEED (default: the time), CHAOS_OUT (build/chaos: the run's log,
# and its outputs, recordings and node logs under run/), TCAP_BIN_DIR (build/bin).
# Exit status: 0 every accepted frame recorded, 1 not (or another check failed), 2 usage,
# not root, or not built.
set -euo pipefail
cd "$(dirname "$0")/.."

duration=${1:-120}
edges=${2:-6}
fps=25
bin=${TCAP_BIN_DIR:-build/bin}
out=$(realpath -m "${CHAOS_OUT:-build/chaos}")
if [[ "$duration" =~ ^([0-9]+)f$ ]]; then
  frames=${BASH_REMATCH[1]}
elif [[ "$duration" =~ ^[0-9]+$ ]]; then
  frames=$((duration * fps))
else
  echo "chaos: '$duration' is neither seconds (120) nor frames (3000f)" >&2
  exit 2
fi
[[ "$edges" =~ ^[0-9]+$ && "$edges" -ge 3 && "$edges" -le 200 ]] || { echo "chaos: EDGES must be 3..200, not '$edges'" >&2; exit 2; }
[[ "$frames" -ge 100 ]] || { echo "chaos: at least 100 frames (4 s), not $frames" >&2; exit 2; }
if [ "$(id -u)" -ne 0 ]; then
  echo "chaos: needs root (network namespaces and veth links: CAP_NET_ADMIN); run it with sudo" >&2
  exit 2
fi
for b in tcap_orchestration_tests tcap-fusion-sim tcap-edge-sim; do
  [ -x "$bin/$b" ] || { echo "chaos: $bin/$b not found; build it (cmake --build build --target $b)" >&2; exit 2; }
done

rm -rf "$out"
mkdir -p "$out"
echo "chaos: $edges edges, $frames frames at $fps fps (~$((frames / fps)) s); log in $out/chaos.log, run in $out/run"
set +e
TCAP_CHAOS_FRAMES=$frames TCAP_CHAOS_EDGES=$edges TCAP_CHAOS_KEEP="$out/run" \
  "$bin/tcap_orchestration_tests" --gtest_filter='ChaosCluster.*' > "$out/chaos.log" 2>&1 &
test_pid=$!
tail -n +1 -f "$out/chaos.log" --pid "$test_pid" | grep --line-buffered '^chaos:'
wait "$test_pid"
rc=$?
set -e
if grep -q '^\[  SKIPPED \]' "$out/chaos.log"; then
  echo "chaos: the test was skipped:" && grep -A2 'Skipped' "$out/chaos.log" >&2
  exit 2
fi
if ! grep -q '^chaos: every accepted frame recorded:' "$out/chaos.log"; then
  echo "chaos: every accepted frame recorded: no (the run stopped before its check)"
fi
if [ "$rc" -ne 0 ] || ! grep -q '^chaos: every accepted frame recorded: yes' "$out/chaos.log"; then
  echo "chaos: FAILED; the checks that failed:"
  grep -B1 -A3 'Failure$' "$out/chaos.log" || true
  exit 1
fi
echo "chaos: OK"
