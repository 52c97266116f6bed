"""A run's inputs and outputs that need no ROS, whichever backend runs it.

run_stack.py's option types, the run folder, the progress line, the errors
and the one results writer. The graph launcher (`launcher`, rclpy) and the
batch backend (`backends`, no ROS) both use them, so a batch run never
imports rclpy. No ROS here.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from sd2_common.fileio import FAILED_SUFFIX, atomic_write_text, write_json

COMPOSE_CHOICES = ("off", "single", "events")
MAX_DOMAIN_ID = 232     # ROS 2: 0..232 (0..101 keep clear of Linux's ephemeral ports)


class LaunchError(RuntimeError):
    """A run refused before it starts (bad options, folder, domain) or failed while it ran."""


@dataclass
class StallWatch:
    """Notice a graph whose simulated time has stopped: no tick for `limit` s of wall time.

    In lockstep the simulator steps only when the controller's command for the last tick arrives, so a
    node that refuses or loses a message stops the whole graph while every process stays alive (session
    20: the gait memory refused a correction and the walk sat idle until the 3000 s wall timeout). A
    limit of 0 turns the watch off.
    """

    limit: float
    last_sim: float = float("nan")
    since: float = float("nan")

    def __post_init__(self) -> None:
        if not (self.limit >= 0.0 and math.isfinite(self.limit)):
            raise ValueError(f"stall limit must be a finite number of seconds >= 0, got {self.limit}")

    def stalled(self, sim_time: float, now: float) -> Optional[float]:
        """Return the wall seconds without a tick if they exceed the limit, else None."""
        if sim_time != self.last_sim:
            self.last_sim, self.since = sim_time, now
            return None
        idle = now - self.since
        return idle if self.limit > 0.0 and idle > self.limit else None


@dataclass
class Progress:
    """The one-line progress display of a run, on a terminal only."""

    tty: bool
    last: float = 0.0
    wall0: float = field(default_factory=time.monotonic)

    def show(self, text: str, force: bool = False) -> None:
        if not self.tty:
            return
        now = time.monotonic()
        if force or now - self.last > 0.25:
            self.last = now
            sys.stderr.write("\r\033[K" + text)
            sys.stderr.flush()

    def done(self) -> None:
        if self.tty:
            sys.stderr.write("\n")


def domain_arg(text: str) -> str:
    """Parse --domain-id (an argparse type): 'auto' or an integer 0..232."""
    if text == "auto":
        return text
    try:
        d = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--domain-id must be 'auto' or an integer 0..{MAX_DOMAIN_ID}, "
                                         f"got {text!r}") from None
    if not 0 <= d <= MAX_DOMAIN_ID:
        raise argparse.ArgumentTypeError(f"--domain-id must be within 0..{MAX_DOMAIN_ID}, got {d}")
    return str(d)


def positive_int(text: str) -> int:
    """Parse a count such as --steps (an argparse type): an integer >= 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer >= 1, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {n}")
    return n


def prepare_out_dir(out: Path) -> None:
    """Create the run folder; refuse one that holds files or cannot be made."""
    if out.exists() and not out.is_dir():
        raise LaunchError(f"--out {out} exists and is not a folder")
    if out.exists() and any(out.iterdir()):
        raise LaunchError(f"--out {out} exists and is not empty")
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".write_test"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        raise LaunchError(f"--out {out}: cannot create a run folder there ({e.strerror})") from None


class Terminated(BaseException):
    """SIGTERM reached the launcher (a job scheduler, `kill`, a timeout)."""


def write_results(out: Path, summary: dict, neurons_out: Optional[str] = None) -> dict:
    """Write a run's results (the one writer).

    Summary.json always; the trained neuron values to `neurons_out` only if the run
    succeeded (status ok, no fall). A failed run leaves nothing that could pass for
    a good result: its neuron and learned-gait files in the run folder get the
    suffix '.failed' and summary.json lists them. Returns what was done.
    """
    ok = summary.get("status") == "ok" and not summary.get("fell")
    done: dict[str, Any] = {"neurons_out": None, "marked_failed": []}
    produced = sorted(list(out.glob("neurons_*.json")) + list(out.glob("learned_gaits*.yaml")),
                      key=os.path.getmtime)
    if ok:
        last = [p for p in produced if p.name.startswith("neurons_")]
        if neurons_out and last:
            atomic_write_text(neurons_out, last[-1].read_text(encoding="utf-8"))
            done["neurons_out"] = str(neurons_out)
    else:
        for p in produced:
            p.replace(p.with_name(p.name + FAILED_SUFFIX))
            done["marked_failed"].append(p.name + FAILED_SUFFIX)
    summary = dict(summary, results=done)
    write_json(out / "summary.json", summary)
    return done
