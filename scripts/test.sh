#!/usr/bin/env bash
# Sets up (apt packages), builds, and runs every test (ctest), including the Shelf
# regression test that replays ../shared/data/shelf.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 900
