#!/usr/bin/env bash
# The main job on a bundled example: sets up, builds, then runs lang2ltl on examples/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
set -x
./build/lang2ltl patterns --lbt | head -20
