#!/usr/bin/env bash
# The headline: set the project up if needed, then the whole ROS 2 graph walks
# the robot from level ground onto a +7 deg slope it is never told about; at
# the end of every phase the sensor unit compares the COG projection from the
# foot gauges with the level gait's, holds the primitive point that reads off,
# the adaptive unit trains it, and the robot walks on with the learned PP.
# Recorded to MCAP, then the figures. About 70 s of wall time after setup
# (the four robot-side nodes composed in one process, `--compose events`).
# Extra arguments go to run_stack.py (e.g. --slope 3 --seed 0 --steps 8).
# The static-learning demo of the paper's first experiment:
#   python scripts/run_stack.py static --slope 5 --pp 2 --rounds 1
set -eo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
# shellcheck disable=SC1091
source scripts/env.sh
OUT="runs/$(date +%Y%m%d-%H%M%S)-demo"
python scripts/run_stack.py climb --slope 7 --seed 5 --steps 6 --compose events --out "$OUT" "$@"
python scripts/analyze_bag.py "$OUT"
python - "$OUT/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
ref, last = s["reference_x_over_l_by_pp"], s["cog_x_over_l_by_step"][-1]
print(f"\nclimb onto {s['slope_deg']:+g} deg: fell {s['fell']}, {s['steps_completed']} steps; "
      + ", ".join(f"PP{r['pp']} trained in {r['training_steps']} steps" for r in s["rounds"]))
print("last step X/L - level, per PP: " + " ".join(f"{x - r:+.3f}" for x, r in zip(last, ref)))
PY
echo
echo "results: $OUT/summary.json, $OUT/bag/ (rosbag2 MCAP), $OUT/figures/*.png"
echo "how it does over slopes and seeds: docs/climb.md"
