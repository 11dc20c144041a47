#!/usr/bin/env bash
# The cost of DDS Security: the Shelf rig (5 tcap-edge processes replaying Shelf's detections
# live at 25 fps, one tcap-fusion, loopback DDS) run RUNS times without and with security
# (`tcap security init`), alternating; prints fusion's complete frames and capture-to-
# skeletons latency per run. `tcap bench transport` runs its nodes in one process, where
# Cyclone delivers locally and never encrypts, so the cost is measured across processes here.
#   bash scripts/bench_security.sh [RUNS]     (needs build/bin and SHARED/data/shelf)
set -euo pipefail
runs=${1:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/bin
shelf=${TCAP_SHARED_DIR:-$root/shared}/data/shelf
work=$(mktemp -d /tmp/tcap_bench_security.XXXXXX)
domain=$((100 + $$ % 100))
cd "$work"
{
  echo "name: shelf"
  echo "rig: {calibration: $shelf/calibration.json}"
  echo "cameras:"
  for c in 0 1 2 3 4; do echo "  - {id: \"$c\", source: {replay: $shelf/detection}}"; done
  echo "dds: {domain: $domain}"
} > rig.yaml
"$bin/tcap" security init --config rig.yaml --out security > /dev/null

run() {  # $1: plain|secured, $2: run number
  local start=$((($(date +%s) + 6) * 1000000000)) sec=()
  [ "$1" = secured ] && sec=(--security security/fusion)
  "$bin/tcap-fusion" --calibration "$shelf/calibration.json" --out "out_$1_$2" --frames 300 --idle-timeout 10 \
    --domain "$domain" "${sec[@]}" > "fusion_$1_$2.log" 2>&1 &
  for c in 0 1 2 3 4; do
    [ "$1" = secured ] && sec=(--security "security/edge-$c")
    "$bin/tcap-edge" --camera "$c" --calibration "$shelf/calibration.json" --detections "$shelf/detection" --fps 25 \
      --last-frame 299 --start-at-ns "$start" --domain "$domain" "${sec[@]}" > "edge_$1_$2_$c.log" 2>&1 &
  done
  wait
  echo "$1 run $2: $(grep -oE '(complete_frames|end_to_end_p50_ms|end_to_end_p99_ms) [0-9.]+' "fusion_$1_$2.log" | tr '\n' ' ')"
}
for i in $(seq "$runs"); do run plain "$i"; run secured "$i"; done
echo "logs: $work"
