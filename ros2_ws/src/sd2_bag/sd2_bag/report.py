"""The whole analysis of a run: figures and summary.txt from its bag (`python scripts/analyze_bag.py RUN`).

No ROS here.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional

from sd2_bag.analysis import (BagData, XLTrace, mean_xl_per_pp, read_bag, rounds_summary,
                              setpoint_steps, training_trace, xl_trace)
from sd2_bag.mcap_bag import find_bag
from sd2_bag.plots import (plot_forces, plot_gait_overlay, plot_joints_neurons, plot_rounds,
                           plot_training, plot_xl_trace)
from sd2_common import topics
from sd2_common.topics import resolved


@dataclass
class Analysis:
    bag: Path
    out_dir: Path
    figures: List[Path] = field(default_factory=list)
    summary_path: Optional[Path] = None
    mean_xl_pp: List[float] = field(default_factory=list)
    rounds: List[dict] = field(default_factory=list)
    counts: Dict[str, int] = field(default_factory=dict)


def analyze(run: str | os.PathLike, out_dir: Optional[str | os.PathLike] = None,
            reference: Optional[str | os.PathLike] = None) -> Analysis:
    """Figures + summary.txt for a run folder or bag. Default output: RUN_DIR/figures."""
    bag = find_bag(run)
    run_dir = Path(run) if Path(run).is_dir() else Path(run).parent
    if out_dir is None:
        out_dir = run_dir / "figures"
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    data = read_bag(bag)
    ref_data = read_bag(reference) if reference is not None else None
    res = Analysis(bag, out, counts={t: len(m) for t, m in sorted(data.messages.items())})

    trace = xl_trace(data)
    ref_trace = xl_trace(ref_data) if ref_data is not None else None
    if trace is not None:
        res.figures.append(plot_forces(trace, out / "forces.png"))
        res.figures.append(plot_xl_trace(trace, out / "xl_trace.png", ref_trace))
        res.mean_xl_pp = mean_xl_per_pp(trace)
    tr = training_trace(data, trace)
    if tr is not None:
        res.figures.append(plot_training(tr, out / "training.png"))
        res.figures.append(plot_joints_neurons(tr, out / "joints_neurons.png"))
        res.rounds = rounds_summary(tr)
        if len(res.rounds) > 1:
            res.figures.append(plot_rounds(res.rounds, out / "rounds.png"))
    overlay = plot_gait_overlay(setpoint_steps(data), out / "gait_overlay.png",
                                setpoint_steps(ref_data) if ref_data is not None else None)
    if overlay is not None:
        res.figures.append(overlay)
    res.summary_path = write_summary(res, data, trace, ref_trace)
    return res


def _fmt(v: float) -> str:
    return "nan" if not math.isfinite(v) else f"{v:.3f}"


def write_summary(res: Analysis, data: BagData, trace: Optional[XLTrace],
                  ref_trace: Optional[XLTrace]) -> Path:
    lines = [f"bag: {res.bag}",
             f"complete: {data.complete}",
             f"duration_s (log time): {(data.end_ns - data.start_ns) * 1e-9:.3f}",
             "messages:"]
    lines += [f"  {t}: {n}" for t, n in res.counts.items()]
    if trace is not None:
        lines.append(f"last_step_count: {int(trace.step.max()) if len(trace.step) else 0}")
        lines.append("mean_xl_per_pp (PP0..PP7): " + " ".join(_fmt(v) for v in res.mean_xl_pp))
        if ref_trace is not None:
            ref = mean_xl_per_pp(ref_trace)
            lines.append("reference_mean_xl_per_pp: " + " ".join(_fmt(v) for v in ref))
    else:
        lines.append("no /foot_forces: no X/L trace")
    gt = data.messages.get(resolved(topics.GROUND_TRUTH), [])
    if gt:
        fell = [m for _, m in gt if m.fell]
        lines.append(f"fell: {bool(fell)}" + (f" ({fell[0].fall_reason})" if fell else ""))
    if res.rounds:
        lines.append("training rounds (round: steps, converged, PPs, total |joint change| deg, final X/L):")
        for d in res.rounds:
            lines.append(f"  {d['round']}: {d['training_steps']}, {d['converged']}, {d['pps']}, "
                         f"{math.degrees(d['total_joint_change_rad']):.3f}, {_fmt(d['final_xl'])}")
        lines.append(f"converged: {all(d['converged'] for d in res.rounds)}")
    lines.append("figures: " + ", ".join(p.name for p in res.figures))
    path = res.out_dir / "summary.txt"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path
