#!/usr/bin/env python3
"""Render one climb as a GIF for the README: level ground, the edge, the slope, from the side.

    python scripts/climb_gif.py                                  # +5 deg, seed 1 -> docs/figures/climb.gif
    python scripts/climb_gif.py --slope 3 --seed 0 --from-step 1 --to-step 5 --out /tmp/c.gif

The climb runs through the batch runner (the same episode as `run_stack.py
climb --backend batch`); frames are rendered with the sim node's video view
(sd2_sim.visual.SIDE_VIEW) every --every ticks while the robot walks and
every --every-held ticks while a PP is held for training, between complete
steps --from-step and --to-step. Each frame carries a caption: step, phase,
what the sensor unit is doing. Prints the run's result.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from sd2_bringup.batch import run_planned_episode
from sd2_bringup.scenarios import episodes, scenario_args
from sd2_sim.visual import SIDE_VIEW, write_gif

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--slope", type=float, default=5.0)
    ap.add_argument("--seed", type=int, default=6)
    ap.add_argument("--steps", type=int, default=8, help="the climb's --steps")
    ap.add_argument("--from-step", type=int, default=1)
    ap.add_argument("--to-step", type=int, default=5)
    ap.add_argument("--every", type=int, default=60, help="ticks between frames while walking")
    ap.add_argument("--every-held", type=int, default=400, help="ticks between frames while a PP is held")
    ap.add_argument("--width", type=int, default=480)
    ap.add_argument("--height", type=int, default=270)
    ap.add_argument("--fps", type=float, default=12.0)
    ap.add_argument("--out", type=Path, default=ROOT / "docs/figures/climb.gif")
    a = ap.parse_args(argv)
    run_dir = Path(tempfile.mkdtemp(prefix="sd2-gif-"))
    (ep,) = list(episodes(scenario_args("climb", slope=a.slope, seed=a.seed, steps=a.steps), run_dir))
    frames: list[np.ndarray] = []

    def observer(k, sim, obs, gs):
        if gs is None or not a.from_step <= gs.step_count < a.to_step:
            return
        if k % (a.every_held if gs.holding else a.every):
            return
        img = Image.fromarray(sim.render(a.width, a.height, **SIDE_VIEW))
        what = "holding PP%d: learning" % gs.pp if gs.holding else "walking"
        ImageDraw.Draw(img).text((8, 6), f"{a.slope:+g} deg, never told   step {gs.step_count}  phase {gs.phase}"
                                         f"   {what}   t {obs.t:6.1f} s", fill=(255, 255, 255))
        frames.append(np.asarray(img))

    r = run_planned_episode(ep, observer=observer)
    s = r.summary
    a.out.parent.mkdir(parents=True, exist_ok=True)
    write_gif(frames, str(a.out), fps=a.fps)
    print(f"{len(frames)} frames -> {a.out} ({a.out.stat().st_size / 1e6:.1f} MB); climb: fell {s['fell']}, "
          f"steps {s['steps_completed']}, rounds {[(x['pp'], x['training_steps']) for x in s['rounds']]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
