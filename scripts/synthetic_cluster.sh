#!/usr/bin/env bash
# The second example: the local cluster on the synthetic 8-camera rig (fusion + 8 edge
# processes over Cyclone DDS on loopback; nothing to bring). Shows the live per-node table
# on a terminal; writes build/synthetic-8/ (keypoints3d/, run.tcaprec, summary.json, logs/)
# and prints the summary table.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build/bin/tcap cluster --config orchestration/configs/synthetic-8.yaml --out build/synthetic-8
