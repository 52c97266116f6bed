#!/usr/bin/env python3
"""Posture corrections each PP of the level gait needs on uniform slopes, and whether they stand.

`sd2_bringup.slope_feasibility.main` (docs/slope-feasibility.md). Usage
(project env): python scripts/slope_corrections.py --help
"""
import sys

from sd2_bringup.slope_feasibility import main

if __name__ == "__main__":
    sys.exit(main())
