#!/usr/bin/env bash
# The main job: sets up, builds, replays the Shelf benchmark and scores it.
# Output: build/shelf/keypoints3d/NNNNNN.json (EasyMocap layout) and the PCP report.
set -euo pipefail
cd "$(dirname "$0")/.."
shelf="${TCAP_SHELF_DIR:-../shared/data/shelf}"
bash scripts/setup.sh
bash scripts/build.sh
build/bin/tcap replay --calibration "$shelf/calibration.json" --detections "$shelf/detection" --out build/shelf
gt="$shelf/gt.txt"
[ -f "$gt" ] || gt="$shelf/gt_dev.txt"
build/bin/tcap eval shelf --gt "$gt" --pred build/shelf/keypoints3d --json build/shelf/pcp.json
