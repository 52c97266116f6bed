#!/usr/bin/env python3
"""Republish a recorded bag on its topics: `python scripts/replay_bag.py BAG --help`."""
import sys

from sd2_bag.replay import main

if __name__ == "__main__":
    sys.exit(main())
