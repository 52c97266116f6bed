"""Figures of an sd2 run from the traces of `sd2_bag.analysis` (matplotlib, headless Agg backend).

The one plotting module: scripts/analyze_bag.py draws a recorded run with
it, scripts/reproduce_paper.py the paper's figures from batch runs
(`analysis.training_trace_from_rows` turns a RunMonitor's training trace
into the TrainingTrace these functions take). No ROS here.
"""
from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Optional, Tuple

import numpy as np

from sd2_bag.analysis import N_PP, TrainingTrace, XLTrace, xl_per_step

FIG_DPI = 110
# Foot-length units of the support area per phase, with the layout of eqs. (1)-(2):
# right foot 0..1 (phases 8-3) or 1..2 (phases 4-7), left foot 0.5..1.5.
SUPPORT_AREA = {1: (0.0, 1.5), 2: (0.5, 1.5), 3: (0.5, 1.5), 4: (0.5, 2.0),
                5: (0.5, 2.0), 6: (1.0, 2.0), 7: (1.0, 2.0), 8: (0.0, 1.5)}


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    _plt().close(fig)
    return path


def _shade_support(ax, spp: int) -> None:
    for ph, (lo, hi) in SUPPORT_AREA.items():
        ax.fill_between([(ph - 1) * spp, ph * spp], lo, hi, color="tab:green", alpha=0.12,
                        lw=0, label="support area (eqs. 1-2 layout)" if ph == 1 else None)
    for ph in range(1, N_PP + 1):
        ax.axvline(ph * spp, color="0.7", lw=0.5)


def plot_forces(trace: XLTrace, path: Path) -> Path:
    plt = _plt()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    t = trace.t - trace.t[0]
    for k, lab in enumerate(["left toe", "left heel", "right toe", "right heel"]):
        a1.plot(t, trace.forces[:, k], lw=0.8, label=lab)
    a1.plot(t, trace.forces.sum(axis=1), "k", lw=0.8, label="total")
    a1.set_ylabel("gauge force (N)")
    a1.legend(ncol=5, fontsize=8, loc="upper right")
    a1.set_title("Strain-gauge forces")
    a2.plot(t, trace.xl, lw=0.8)
    a2.set_ylabel("X/L (eqs. 1-3)")
    a2.set_xlabel("time since first reading (s, sim time)")
    for a in (a1, a2):
        a.grid(alpha=0.3)
    return _save(fig, path)


def plot_xl_trace(trace: XLTrace, path: Path, reference: Optional[XLTrace] = None,
                  max_steps: int = 12) -> Path:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(10, 4.8))
    spp = int(np.median(trace.setpoints_per_phase[trace.phase > 0])) \
        if (trace.phase > 0).any() else 250
    _shade_support(ax, spp)
    steps = xl_per_step(trace)
    keys = sorted(steps)
    if len(keys) > max_steps:   # first, last and evenly spaced ones in between
        keys = sorted({keys[int(round(i))] for i in np.linspace(0, len(keys) - 1, max_steps)})
    cmap = plt.get_cmap("viridis")
    for i, s in enumerate(keys):
        x, y = steps[s]
        ax.plot(x, y, lw=1.0, color=cmap(i / max(1, len(keys) - 1)), label=f"step {s}")
    if reference is not None:
        rsteps = xl_per_step(reference)
        if rsteps:
            x, y = rsteps[sorted(rsteps)[-1]]
            ax.plot(x, y, "k--", lw=1.4, label="reference (last step)")
    ax.set_xlim(0, N_PP * spp)
    ax.set_xlabel(f"setpoint in step ({spp} per phase; PP k at the end of phase k)")
    ax.set_ylabel("COG projection X/L")
    ax.set_title("COG projection from the foot gauges, per step (cf. paper Fig. 5)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=4, loc="upper left")
    return _save(fig, path)


def _training_x(tr: TrainingTrace) -> Tuple[np.ndarray, str]:
    if len(np.unique(tr.round)) > 1:
        return np.arange(len(tr.training_step)), "training step (all rounds in sequence)"
    return tr.training_step, "training step"


def _round_marks(ax, tr: TrainingTrace, x: np.ndarray) -> None:
    starts = np.nonzero(np.diff(tr.round) != 0)[0] + 1
    for s in starts:
        ax.axvline(x[s], color="0.5", lw=0.6, ls=":")


def plot_training(tr: TrainingTrace, path: Path, title: Optional[str] = None,
                  target_xl: Optional[float] = None) -> Path:
    """X/L, df against df_bal and z per training step; ``target_xl`` draws the level gait's X/L."""
    plt = _plt()
    x, xlab = _training_x(tr)
    fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
    axes[0].plot(x, tr.xl, lw=0.8)
    if target_xl is not None:
        axes[0].axhline(target_xl, color="k", ls="--", lw=0.8, label=f"target {target_xl:g} (level gait)")
        axes[0].legend(fontsize=8, loc="lower right")
    axes[0].set_ylabel("X/L at trained PP")
    axes[1].plot(x, tr.df, lw=0.8, label="df")
    axes[1].plot(x, tr.df_bal, "k--", lw=1.0, label="df_bal (level)")
    axes[1].set_ylabel("df = f_heel - f_toe (N)")
    axes[1].legend(fontsize=8)
    axes[2].plot(x, tr.z, lw=0.8)
    axes[2].set_ylabel("reinforcement z (N)")
    axes[2].set_xlabel(xlab)
    axes[0].set_title(title or "Adaptive-unit training (cf. paper Figs. 8 and 12)")
    for a in axes:
        a.grid(alpha=0.3)
        _round_marks(a, tr, x)
    return _save(fig, path)


def plot_joints_neurons(tr: TrainingTrace, path: Path, title: Optional[str] = None) -> Path:
    plt = _plt()
    x, xlab = _training_x(tr)
    fig, axes = plt.subplots(2, 3, figsize=(12, 6), sharex=True)
    # joint neuron j -> the joint whose change it makes (conventions.md)
    for j, (joint, name) in enumerate([(0, "j=1 hip pitch pair"), (2, "j=2 left ankle pitch"),
                                       (6, "j=3 right ankle pitch")]):
        axes[0, j].plot(x, np.degrees(tr.joint_change[:, joint]), lw=0.9)
        axes[0, j].set_title(name, fontsize=10)
        axes[1, j].plot(x, tr.w[:, j], lw=0.9, color="tab:red")
        axes[1, j].set_xlabel(xlab)
        for a in (axes[0, j], axes[1, j]):
            a.grid(alpha=0.3)
            _round_marks(a, tr, x)
    axes[0, 0].set_ylabel("joint change (deg)")
    axes[1, 0].set_ylabel("joint neuron w")
    fig.suptitle(title or "Joint changes and joint-neuron values (cf. paper Figs. 9-11)")
    return _save(fig, path)


def plot_rounds(rounds: List[dict], path: Path) -> Path:
    plt = _plt()
    r = [d["round"] for d in rounds]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.bar(r, [d["training_steps"] for d in rounds],
           color=["tab:blue" if d["converged"] else "tab:gray" for d in rounds])
    a1.set_xlabel("round")
    a1.set_ylabel("training steps (grey: not converged)")
    a2.plot(r, [d["final_xl"] for d in rounds], "o-", label="final X/L")
    a2b = a2.twinx()
    a2b.plot(r, np.degrees([d["total_joint_change_rad"] for d in rounds]), "s--",
             color="tab:orange", label="total |joint change|")
    a2.set_xlabel("round")
    a2.set_ylabel("X/L at the end of the round")
    a2b.set_ylabel("total |joint change| (deg)")
    for a in (a1, a2):
        a.grid(alpha=0.3)
    fig.suptitle("Training rounds (cf. paper Fig. 12)")
    return _save(fig, path)


def plot_gait_overlay(steps: Dict[int, Tuple[np.ndarray, np.ndarray, str]], path: Path,
                      reference: Optional[Dict[int, Tuple[np.ndarray, np.ndarray, str]]] = None,
                      title: Optional[str] = None) -> Optional[Path]:
    """Joint setpoints of the reference (or first) step against the last step (cf. Fig. 15)."""
    if not steps:
        return None
    last = steps[max(steps)]
    base = None
    if reference:
        base = reference[max(reference)]
    elif len(steps) > 1:
        base = steps[min(steps)]
    plt = _plt()
    names = ["L hip pitch", "L hip roll", "L ankle pitch", "L ankle roll",
             "R hip pitch", "R hip roll", "R ankle pitch", "R ankle roll"]
    fig, axes = plt.subplots(2, 4, figsize=(13, 6), sharex=True)
    for j, ax in enumerate(axes.ravel()):
        if base is not None:
            ax.plot(base[0], np.degrees(base[1][:, j]), "k--", lw=1.0, label=base[2] or "first")
        ax.plot(last[0], np.degrees(last[1][:, j]), lw=1.0, label=last[2] or "last")
        ax.set_title(names[j], fontsize=9)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("setpoint in step")
    axes[0, 0].set_ylabel("setpoint (deg)")
    axes[1, 0].set_ylabel("setpoint (deg)")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(title or "Joint setpoint trajectories of a step (cf. paper Fig. 15)")
    return _save(fig, path)


def plot_curves(curves: List[Tuple[np.ndarray, str, str]], path: Path, title: str,
                ylabel: str = "X/L", xlabel: str = "setpoint in the step") -> Path:
    """Labelled curves over one x axis: (y, matplotlib format, label) each (cf. paper Figs. 5 and 14)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4))
    for y, fmt, label in curves:
        ax.plot(y, fmt, lw=1, label=label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=8)
    ax.set_title(title)
    return _save(fig, path)
