#!/usr/bin/env python3
"""Figures and summary.txt for a recorded sd2 run.

usage: analyze_bag.py RUN_DIR [--out DIR] [--reference RUN_DIR_OR_BAG]

RUN_DIR is a run folder holding bag/ or a bag folder itself (or an .mcap file).
A bag left unfinished by a recorder that died (no metadata.yaml, its writer's
lock free) is finished first, in place: every readable message kept.
"""
from __future__ import annotations

import argparse
import sys

from sd2_bag.mcap_bag import find_bag, recover_if_abandoned
from sd2_bag.report import analyze


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir", help="run folder (with bag/), bag folder or .mcap file")
    ap.add_argument("--out", help="output folder (default RUN_DIR/figures)")
    ap.add_argument("--reference", help="run or bag to compare with (e.g. level walking)")
    a = ap.parse_args(argv)
    for p, what in ((a.run_dir, "run"), (a.reference, "reference")):
        if p is None:
            continue
        try:
            bag = find_bag(p)
        except FileNotFoundError as e:
            print(f"analyze_bag: {what}: {e}", file=sys.stderr)
            return 1
        if bag.is_dir():
            # A bag whose recorder died with it (run_stack --compose killed with -9): finished first, so that
            # every reader, not only this tool's tolerant one, reads it afterwards
            rep = recover_if_abandoned(bag)
            if rep is not None:
                print(f"bag {bag} was not finished (its recorder died): recovered {rep.message_count} messages"
                      + (f" ({rep.error})" if rep.error else ""))
    res = analyze(a.run_dir, a.out, a.reference)
    print(f"bag: {res.bag}")
    for f in res.figures:
        print(f"figure: {f}")
    print(f"summary: {res.summary_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
