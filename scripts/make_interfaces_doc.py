#!/usr/bin/env python3
"""Regenerate the parameter tables of docs/interfaces.md from the nodes' parameter specs.

The specs are the code the nodes declare their parameters from; the tables
go between the <!-- params:begin --> and <!-- params:end --> markers.
"""
import math
from pathlib import Path

from sd2_control.config import GAIT_SPECS, PI_SPECS
from sd2_learning.config import AU_SPECS
from sd2_sim.config import SIM_SPECS
from sd2_common.fileio import replace_section

DOC = Path(__file__).resolve().parents[1] / "docs" / "interfaces.md"


def table(name, specs):
    rows = [f"### {name}", "", "| parameter | default | range | meaning |", "|---|---|---|---|"]
    for k, (v, desc, rng) in specs.items():
        if isinstance(v, float) and math.isnan(v):
            v = "NaN"
        r = f"{rng[0]} .. {rng[1]}" if rng else ""
        rows.append(f"| `{k}` | `{v}` | {r} | {desc} |")
    return "\n".join(rows) + "\n"


def main():
    body = "\n".join([
        "All parameters are read-only (declared once at start; the cores are built from them).",
        "`sim_node` also takes every field of `RobotParams` (`sd2_sim/robot_params.py`, each with its reason).", "",
        table("sim_node (sd2_sim)", SIM_SPECS), table("pi_controller (sd2_control)", PI_SPECS),
        table("gait_memory (sd2_control)", GAIT_SPECS), table("adaptive_unit (sd2_learning)", AU_SPECS)])
    replace_section(DOC, "<!-- params:begin -->", "<!-- params:end -->",
                    "<!-- params:begin -->\n" + body + "<!-- params:end -->")
    print(f"wrote {DOC}")


if __name__ == "__main__":
    main()
