#!/usr/bin/env bash
# The main job: set the project up if needed, run the default scenario through
# the whole ROS 2 graph (the robot, on a 5 deg slope with the gait designed for
# level ground, walks to PP2 and learns to stand there as stably as on level
# ground), record it, and make the paper-style figures.
# Extra arguments go to run_stack.py (e.g. --slope 3 --seed 4).
set -eo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
# shellcheck disable=SC1091
source scripts/env.sh
OUT="runs/$(date +%Y%m%d-%H%M%S)-demo"
python scripts/run_stack.py static --slope 5 --pp 2 --rounds 1 --seed 0 --out "$OUT" "$@"
python scripts/analyze_bag.py "$OUT"
echo
echo "results: $OUT/summary.json, $OUT/bag/ (rosbag2 MCAP), $OUT/figures/*.png"
