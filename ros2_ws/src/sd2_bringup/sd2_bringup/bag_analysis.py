"""Read an sd2 run's bag and turn it into the paper's traces and figures.

Reads any rosbag2 MCAP bag folder (or one .mcap file) with the schemas stored
in it (mcap_ros2's dynamic decoder), so it needs neither ROS nor the project's
built messages. A damaged tail (recorder killed) is tolerated: every readable
message is used.

X/L is computed from the strain gauges with the paper's eqs. (1)-(3), the
right heel being the origin and the feet laid out as the equations assume:
    A (phases 8, 1, 2, 3): X/L = (1.5 F_lt + 0.5 F_lh + F_rt) / F_tot
    B (phases 4..7):       X/L = (1.5 F_lt + 0.5 F_lh + 2 F_rt + F_rh) / F_tot
The phase of a force sample is the one of the latest /gait_state stamped at
or before it (header stamps, i.e. sim time).
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np
from mcap_ros2.decoder import DecoderFactory

from sd2_bringup.mcap_bag import find_mcap_files, iter_bag_messages
from sd2_common import topics
from sd2_common.topics import resolved

N_PP = 8
# Foot-length units of the support area per phase, with the layout of eqs. (1)-(2):
# right foot 0..1 (phases 8-3) or 1..2 (phases 4-7), left foot 0.5..1.5.
SUPPORT_AREA = {1: (0.0, 1.5), 2: (0.5, 1.5), 3: (0.5, 1.5), 4: (0.5, 2.0),
                5: (0.5, 2.0), 6: (1.0, 2.0), 7: (1.0, 2.0), 8: (0.0, 1.5)}
MIN_TOTAL_FORCE = 1.0   # N; below it the feet are unloaded and X/L is undefined
FIG_DPI = 110


# ---------------------------------------------------------------- reading
def find_bag(path: str | os.PathLike) -> Path:
    """The bag folder (or .mcap file) for a run folder, a bag folder or a file."""
    p = Path(path)
    if p.is_file() and p.suffix == ".mcap":
        return p
    for cand in (p / "bag", p):
        if cand.is_dir() and find_mcap_files(cand):
            return cand
    raise FileNotFoundError(f"no rosbag2 MCAP bag in {p} (looked in {p / 'bag'} and {p})")


@dataclass
class BagData:
    path: Path
    types: Dict[str, str]                                  # topic -> 'pkg/msg/Type'
    messages: Dict[str, List[Tuple[int, Any]]]             # topic -> [(log_time_ns, msg)]
    complete: bool = True                                  # False if a damaged tail was skipped

    def count(self, topic: str) -> int:
        return len(self.messages.get(topic, []))

    @property
    def start_ns(self) -> int:
        times = [m[0][0] for m in self.messages.values() if m]
        return min(times) if times else 0

    @property
    def end_ns(self) -> int:
        times = [m[-1][0] for m in self.messages.values() if m]
        return max(times) if times else 0


def read_bag(path: str | os.PathLike, topics: Optional[Sequence[str]] = None) -> BagData:
    """Decode the messages of a bag (folder or .mcap file), sorted by log time per topic."""
    bag = find_bag(path)
    files = [bag] if bag.is_file() else find_mcap_files(bag)
    factory = DecoderFactory()
    types: Dict[str, str] = {}
    messages: Dict[str, List[Tuple[int, Any]]] = {}
    decoders: Dict[tuple, Any] = {}
    errors: List[str] = []
    for schema, ch, rec in iter_bag_messages(files, topics, errors):
        key = (str(ch.topic), ch.id, schema.id)
        dec = decoders.get(key)
        if dec is None:
            dec = factory.decoder_for(ch.message_encoding, schema)
            if dec is None:
                continue
            decoders[key] = dec
            types[ch.topic] = schema.name
        messages.setdefault(ch.topic, []).append((rec.log_time, dec(rec.data)))
    complete = not errors
    for lst in messages.values():
        lst.sort(key=lambda m: m[0])
    return BagData(bag, types, messages, complete)


def stamp_ns(msg: Any) -> int:
    s = msg.header.stamp
    return int(s.sec) * 1_000_000_000 + int(s.nanosec)


def _times(entries: List[Tuple[int, Any]]) -> np.ndarray:
    """Header stamps in seconds, or log times if the stamps were never set."""
    stamps = np.array([stamp_ns(m) for _, m in entries], dtype=np.int64)
    if len(stamps) and not stamps.any():
        stamps = np.array([t for t, _ in entries], dtype=np.int64)
    return stamps.astype(np.float64) * 1e-9


# ---------------------------------------------------------------- X/L (eqs. 1-3)
def xl_from_forces(forces: np.ndarray, phase: np.ndarray) -> np.ndarray:
    """X/L per sample. forces: (N, 4) [l_toe, l_heel, r_toe, r_heel] N; phase: (N,) 1..8.
    NaN where the total force is below MIN_TOTAL_FORCE or the phase is unknown."""
    f = np.asarray(forces, dtype=float)
    ph = np.asarray(phase)
    if f.ndim != 2 or f.shape[1] != 4 or ph.shape != (f.shape[0],):
        raise ValueError(f"forces must be (N, 4) and phase (N,), got {f.shape} and {ph.shape}")
    flt, flh, frt, frh = f.T
    tot = f.sum(axis=1)
    a = 1.5 * flt + 0.5 * flh + frt
    b = 1.5 * flt + 0.5 * flh + 2.0 * frt + frh
    use_b = (ph >= 4) & (ph <= 7)
    with np.errstate(invalid="ignore", divide="ignore"):
        xl = np.where(use_b, b, a) / tot
    bad = ~(tot >= MIN_TOTAL_FORCE) | (ph < 1) | (ph > 8) | ~np.isfinite(xl)
    return np.where(bad, np.nan, xl)


@dataclass
class XLTrace:
    t: np.ndarray               # s, force stamps
    forces: np.ndarray          # (N, 4) N
    xl: np.ndarray              # X/L (NaN where undefined or no gait state yet)
    phase: np.ndarray           # 1..8, 0 before the first gait state
    pp: np.ndarray              # 0..7
    setpoint_index: np.ndarray  # within the phase
    setpoints_per_phase: np.ndarray
    step: np.ndarray            # complete steps walked before this sample
    holding: np.ndarray         # gait held at a PP (static learning)
    learned: np.ndarray
    gait_id: List[str]

    @property
    def setpoint_in_step(self) -> np.ndarray:
        """0 .. 8*setpoints_per_phase-1 (0..1999 by default)."""
        return (self.phase - 1) * self.setpoints_per_phase + self.setpoint_index

    @property
    def xl_cumulative(self) -> np.ndarray:
        """X/L plus the step count: each step moves the right heel (the origin of
        eqs. 1-2) forward by one foot length in the equations' foot layout."""
        return self.xl + self.step


def xl_trace(data: BagData) -> Optional[XLTrace]:
    ff = data.messages.get(resolved(topics.FOOT_FORCES), [])
    if not ff:
        return None
    t = _times(ff)
    forces = np.array([[m.left_toe, m.left_heel, m.right_toe, m.right_heel] for _, m in ff],
                      dtype=float)
    gs = data.messages.get(resolved(topics.GAIT_STATE), [])
    n = len(ff)
    phase = np.zeros(n, dtype=int)
    pp = np.zeros(n, dtype=int)
    spi = np.zeros(n, dtype=int)
    spp = np.ones(n, dtype=int)
    step = np.zeros(n, dtype=int)
    holding = np.zeros(n, dtype=bool)
    learned = np.zeros(n, dtype=bool)
    gait_id = [""] * n
    if gs:
        gt = _times(gs)
        order = np.argsort(gt, kind="stable")
        gt = gt[order]
        gmsgs = [gs[i][1] for i in order]
        # Latest gait state at or before each force sample; a float tolerance of
        # 1 ns keeps equal stamps together.
        idx = np.searchsorted(gt, t + 1e-9, side="right") - 1
        cols = np.array([[g.phase, g.pp, g.setpoint_index, g.setpoints_per_phase, g.step_count,
                          g.holding, g.learned] for g in gmsgs], dtype=np.int64)
        ok = idx >= 0
        sel = cols[idx[ok]]
        phase[ok], pp[ok], spi[ok], spp[ok], step[ok] = sel[:, 0], sel[:, 1], sel[:, 2], \
            np.maximum(sel[:, 3], 1), sel[:, 4]
        holding[ok], learned[ok] = sel[:, 5].astype(bool), sel[:, 6].astype(bool)
        for k in np.nonzero(ok)[0]:
            gait_id[k] = gmsgs[idx[k]].gait_id
    xl = xl_from_forces(forces, phase)
    return XLTrace(t, forces, xl, phase, pp, spi, spp, step, holding, learned, gait_id)


def mean_xl_per_pp(trace: XLTrace, window: int = 1, skip_holding: bool = False) -> List[float]:
    """Mean X/L at each PP (index 0..7): over the samples in the last `window`
    setpoints of the phase ending at that PP. NaN for a PP without samples."""
    if not isinstance(window, int) or window < 1:
        raise ValueError(f"window must be an int >= 1, got {window!r}")
    at_end = (trace.phase > 0) & (trace.setpoint_index >= trace.setpoints_per_phase - window)
    if skip_holding:
        at_end &= ~trace.holding
    out = []
    for k in range(N_PP):
        v = trace.xl[at_end & (trace.pp == k)]
        v = v[np.isfinite(v)]
        out.append(float(v.mean()) if len(v) else math.nan)
    return out


def xl_per_step(trace: XLTrace) -> Dict[int, Tuple[np.ndarray, np.ndarray]]:
    """step number -> (setpoint index within the step, X/L), samples held at a PP excluded."""
    out = {}
    valid = (trace.phase > 0) & ~trace.holding
    for s in np.unique(trace.step[valid]):
        m = valid & (trace.step == s)
        out[int(s)] = (trace.setpoint_in_step[m], trace.xl[m])
    return out


# ---------------------------------------------------------------- training (adaptive unit)
@dataclass
class TrainingTrace:
    t: np.ndarray
    training_step: np.ndarray
    round: np.ndarray
    pp: np.ndarray
    df: np.ndarray
    df_bal: np.ndarray
    df_error: np.ndarray
    z: np.ndarray
    joint: np.ndarray
    direction: np.ndarray
    dq: np.ndarray
    w: np.ndarray               # (N, 3)
    v: np.ndarray               # (N, 12)
    joint_change: np.ndarray    # (N, 8) rad
    converged: np.ndarray
    active: np.ndarray
    xl: np.ndarray              # X/L of the force reading each step used (NaN if unknown)


def _fixed(rows: List[Sequence[float]], width: int) -> np.ndarray:
    out = np.full((len(rows), width), np.nan)
    for i, r in enumerate(rows):
        r = list(r)[:width]
        out[i, :len(r)] = r
    return out


def training_trace(data: BagData, xl: Optional[XLTrace] = None) -> Optional[TrainingTrace]:
    au = [(t, m) for t, m in data.messages.get(resolved(topics.ADAPTIVE_UNIT_STATE), []) if m.active]
    if not au:
        return None
    ms = [m for _, m in au]
    t = _times(au)
    xl_at = np.full(len(ms), np.nan)
    if xl is not None and len(xl.t):
        idx = np.searchsorted(xl.t, t + 1e-9, side="right") - 1
        ok = idx >= 0
        xl_at[ok] = xl.xl[idx[ok]]
    arr = lambda name, dt=float: np.array([getattr(m, name) for m in ms], dtype=dt)  # noqa: E731
    return TrainingTrace(
        t=t, training_step=arr("training_step", np.int64), round=arr("round", np.int64),
        pp=arr("pp", np.int64), df=arr("df"), df_bal=arr("df_bal"), df_error=arr("df_error"),
        z=arr("z"), joint=arr("joint", np.int64), direction=arr("direction", np.int64),
        dq=arr("dq"), w=_fixed([m.w for m in ms], 3), v=_fixed([m.v for m in ms], 12),
        joint_change=_fixed([m.joint_change for m in ms], 8),
        converged=arr("converged", bool), active=arr("active", bool), xl=xl_at)


def rounds_summary(tr: TrainingTrace) -> List[dict]:
    """Per round: training steps (to the first converged state, else the last
    step seen), converged flag, PPs trained and the final total joint change."""
    out = []
    for r in np.unique(tr.round):
        m = tr.round == r
        steps = tr.training_step[m]
        conv = tr.converged[m]
        n = int(steps[np.argmax(conv)]) if conv.any() else int(steps.max())
        jc = tr.joint_change[m][-1]
        out.append({"round": int(r), "training_steps": n, "converged": bool(conv.any()),
                    "pps": sorted(int(p) for p in np.unique(tr.pp[m])),
                    "total_joint_change_rad": float(np.nansum(np.abs(jc))),
                    "final_xl": float(tr.xl[m][-1])})
    return out


# ---------------------------------------------------------------- figures
def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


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
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)
    return path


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
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)
    return path


def _training_x(tr: TrainingTrace) -> Tuple[np.ndarray, str]:
    if len(np.unique(tr.round)) > 1:
        return np.arange(len(tr.training_step)), "training step (all rounds in sequence)"
    return tr.training_step, "training step"


def _round_marks(ax, tr: TrainingTrace, x: np.ndarray) -> None:
    starts = np.nonzero(np.diff(tr.round) != 0)[0] + 1
    for s in starts:
        ax.axvline(x[s], color="0.5", lw=0.6, ls=":")


def plot_training(tr: TrainingTrace, path: Path) -> Path:
    plt = _plt()
    x, xlab = _training_x(tr)
    fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
    axes[0].plot(x, tr.xl, lw=0.8)
    axes[0].set_ylabel("X/L at trained PP")
    axes[1].plot(x, tr.df, lw=0.8, label="df")
    axes[1].plot(x, tr.df_bal, "k--", lw=1.0, label="df_bal (level)")
    axes[1].set_ylabel("df = f_heel - f_toe (N)")
    axes[1].legend(fontsize=8)
    axes[2].plot(x, tr.z, lw=0.8)
    axes[2].set_ylabel("reinforcement z (N)")
    axes[2].set_xlabel(xlab)
    axes[0].set_title("Adaptive-unit training (cf. paper Figs. 8 and 12)")
    for a in axes:
        a.grid(alpha=0.3)
        _round_marks(a, tr, x)
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)
    return path


def plot_joints_neurons(tr: TrainingTrace, path: Path) -> Path:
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
    fig.suptitle("Joint changes and joint-neuron values (cf. paper Figs. 9-11)")
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)
    return path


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
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)
    return path


def setpoint_steps(data: BagData) -> Dict[int, Tuple[np.ndarray, np.ndarray, str]]:
    """step -> (setpoint index in step, (N, 8) joint setpoints rad, gait_id),
    each /joint_setpoints message placed by the latest /gait_state at or before it."""
    sp = data.messages.get(resolved(topics.JOINT_SETPOINTS), [])
    gs = data.messages.get(resolved(topics.GAIT_STATE), [])
    if not sp or not gs:
        return {}
    st, gt = _times(sp), _times(gs)
    order = np.argsort(gt, kind="stable")
    gt = gt[order]
    g = [gs[i][1] for i in order]
    idx = np.searchsorted(gt, st + 1e-9, side="right") - 1
    out: Dict[int, List] = {}
    for k, i in enumerate(idx):
        if i < 0 or g[i].holding or len(sp[k][1].position) != 8:
            continue
        s = g[i]
        out.setdefault(int(s.step_count), []).append(
            ((s.phase - 1) * s.setpoints_per_phase + s.setpoint_index,
             list(sp[k][1].position), s.gait_id))
    return {s: (np.array([r[0] for r in rows]), np.array([r[1] for r in rows]), rows[-1][2])
            for s, rows in out.items()}


def plot_gait_overlay(steps: Dict[int, Tuple[np.ndarray, np.ndarray, str]], path: Path,
                      reference: Optional[Dict[int, Tuple[np.ndarray, np.ndarray, str]]] = None
                      ) -> Optional[Path]:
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
    fig.suptitle("Joint setpoint trajectories of a step (cf. paper Fig. 15)")
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)
    return path


# ---------------------------------------------------------------- the whole analysis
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
