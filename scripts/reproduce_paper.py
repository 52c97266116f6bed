#!/usr/bin/env python3
"""Run the paper's experiments E0-E6 on the simulated SD-2 with several seeds.

Writes docs/reproduction.md and its figures.

    python scripts/reproduce_paper.py              # 10 seeds, all experiments
    python scripts/reproduce_paper.py --seeds 3 --only E1,E3
    python scripts/reproduce_paper.py --jobs 2            # the independent runs on 2 worker processes
    python scripts/reproduce_paper.py --ray [ADDRESS]     # ... or as Ray tasks (docs/scaling.md)

The experiments run the same cores as the ROS graph, in one loop (the batch
runner, bit-identical to the lockstep graph), through the same scenario
definitions as scripts/run_stack.py. The runs of different seeds (and of E0's
slopes, Z's postures) are independent: they go through the sweep engine
(sd2_bringup.sweep.parallel_map), which returns them in order, so the report
does not depend on --jobs.
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from sd2_bag import plots
from sd2_bag.analysis import training_trace_from_rows
from sd2_bringup.batch import run_episode, run_scenario
from sd2_bringup.sweep import LOCAL_RAY, parallel_map
from sd2_bringup.scenarios import episodes, scenario_args
from sd2_control.cog import cog_x_over_l
from sd2_control.config import load_gait

ROOT = Path(__file__).resolve().parents[1]
NEURON_JOINTS = {1: (0, 4), 2: (2,), 3: (6,)}
NEURON_NAME = {1: "hip pitch pair (torso)", 2: "left ankle pitch", 3: "right ankle pitch"}
POOL = {"jobs": 1, "ray": None}     # set by main(): how pmap runs independent runs


def pmap(fn, items):
    """[fn(x) for x in items] on the sweep engine's workers, in order."""
    return parallel_map(fn, items, POOL["jobs"], POOL["ray"])


def med_range(xs):
    xs = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    if not xs:
        return "-"
    return f"{statistics.median(xs):.4g} [{min(xs):.4g}-{max(xs):.4g}]"


def static_round(tmp: Path, slope: float, seed: int, tag: str, neurons_in: str | None = None,
                 rounds: int = 1, pp: int = 2, extra: dict | None = None):
    """One static-learning scenario; returns (round dicts, monitors, neurons file)."""
    out = tmp / tag
    out.mkdir(parents=True, exist_ok=True)
    a = scenario_args("static", slope=slope, pp=pp, rounds=rounds, seed=seed, neurons_in=neurons_in)
    eps = list(episodes(a, out))
    for ep in eps:
        for node, kv in (extra or {}).items():
            ep.params[node].update(kv)
    res = run_scenario(eps)
    empty = {"training_steps": 0, "converged": False, "cog_x_over_l_start": None,
             "cog_x_over_l_end": None, "joint_changes_rad": [0.0] * 8, "joint_changes_deg": [0.0] * 8}
    # the round at the held PP (the approach may have trained a PP before it first: docs/climb.md)
    rounds_ = [next((x for x in r.summary["rounds"] if x["pp"] == pp), dict(empty))
               | {"fell": r.summary["fell"], "approach_rounds": [x for x in r.summary["rounds"] if x["pp"] != pp]}
               for r in res]
    return rounds_, [r.monitor for r in res], str(out / f"neurons_round{len(res)}.json"), res


def _rule_text():
    """Say which convergence rule the static rounds used (the adaptive_unit defaults)."""
    from sd2_learning.driver import DriverConfig
    c = DriverConfig()
    return ("rule: mean df error of the last {} steps within eps".format(c.converge_window)
            if c.converge_rule == "window" else "rule: the first reading within eps (paper)")


def winner(joint_changes):
    """Return the joint neuron whose joints moved most (by |change|)."""
    jc = np.abs(np.asarray(joint_changes))
    return max(NEURON_JOINTS, key=lambda j: jc[list(NEURON_JOINTS[j])].max())


def plot_training(mon, path, title):
    plots.plot_training(training_trace_from_rows(mon.training_trace), path, title, target_xl=1.1)


def plot_joints(mon, path, title):
    plots.plot_joints_neurons(training_trace_from_rows(mon.training_trace), path, title)


def xl_trace(rec):
    return np.array([cog_x_over_l(g, int(ph)) for g, ph in zip(rec["gauges"], rec["phase"])])


class Report:
    """Rows, sections and per-seed data per experiment.

    Kept in OUT/reproduction.json (the report's machine-readable form) so
    that `--only E6` re-runs E6 and keeps the others' measured results.
    """

    ORDER = ("E0", "Z", "E1", "2X2", "DOWN", "LIT", "E4", "E5", "E6")

    def __init__(self, seeds, out: Path):
        import json
        self.seeds = seeds
        self.out = out
        self.cache = out / "reproduction.json"
        self.store = json.loads(self.cache.read_text()) if self.cache.exists() else {}
        self.current = None
        self.rows = []      # (id, experiment, paper, measured, note)
        self.sections = []
        self.data = {}
        self.figdir = out / "figures"
        self.figdir.mkdir(parents=True, exist_ok=True)

    def fig(self, name):
        return self.figdir / name

    def begin(self, name):
        self.current = name
        self.rows, self.sections, self.data = [], [], {}

    def end(self, wall):
        self.store[self.current] = {"rows": self.rows, "sections": self.sections,
                                    "seeds": self.seeds, "wall_s": wall, **self.data}

    def save(self):
        import json
        tmp = self.cache.with_suffix(".tmp")
        tmp.write_text(json.dumps(self.store, indent=1))
        os.replace(tmp, self.cache)


def _e0_slope(job):
    tmp, slope = job
    a = scenario_args("level-walk" if slope == 0 else "slope-walk", slope=slope, steps=1, seed=0)
    ep = next(episodes(a, tmp / f"e0_{slope}"))
    r = run_episode(ep.params, max_ticks=2100, stop_steps=1, record=True)
    return xl_trace(r.trace), (r.summary["cog_x_over_l_by_pp"][2], r.summary["fell"])


def e0(rep: Report, tmp: Path):
    """Level gait vs slopes, no learning (Fig. 5)."""
    traces, pp2 = {}, {}
    slopes = (0.0, 3.0, 5.0, 7.0, -3.0)
    for slope, (tr, v) in zip(slopes, pmap(_e0_slope, [(tmp, s) for s in slopes])):
        traces[slope], pp2[slope] = tr, v
    plots.plot_curves([(traces[0.0], "k-.", "level"), (traces[5.0], "C0-", "+5 deg")], rep.fig("e0_fig5.png"),
                      "E0 (paper Fig. 5): COG projection, level gait on level ground and on +5 deg")
    m = ", ".join(f"{s:+.0f} deg: " + ("fell before PP2" if v is None else f"{v:.3f}{' (fell)' if f else ''}")
                  for s, (v, f) in pp2.items())
    rep.rows.append(("E0", "level gait on slopes, X/L at PP2", "level 1.1, 3 deg 0.85, 5 deg near the edge",
                     m, "seed 0, one step each"))
    rep.sections.append("## E0: the level gait on slopes (Fig. 5)\n\n![E0](figures/e0_fig5.png)\n\n"
                        f"X/L at PP2 measured from the gauges: {m}.\n")


def _e1_seed(job):
    tmp, s, keep = job
    r3, m3, n3, _ = static_round(tmp, 3.0, s, f"s3_{s}")
    r7, m7, _, _ = static_round(tmp, 7.0, s, f"s7_{s}")
    r37, m37, n37, _ = static_round(tmp, 7.0, s, f"c37_{s}", neurons_in=n3)
    c5, mc5, _, _ = static_round(tmp, 5.0, s, f"c5_{s}", neurons_in=n37)
    f5, mf5, _, _ = static_round(tmp, 5.0, s, f"f5_{s}")
    for rs, ms in ((r3, m3), (r7, m7), (r37, m37), (c5, mc5), (f5, mf5)):
        # the held PP's round only (an approach round at PP1 comes first on 7 deg: docs/climb.md)
        rs[0]["trace_stats"] = _trace_stats([x for x in ms[0].training_trace if x["round"] == rs[0].get("round")])
    return r3, r7, r37, c5, f5, ({"s3": m3[0], "s7": m7[0], "c5": mc5[0]} if keep else None)


EPS_N = 1.0          # the paper's eps, 10 x 0.1 N (AUParams default)
Z_LAGS = 4           # training steps back over which z is regressed on the choices made


def _trace_stats(tr, eps_n: float = EPS_N):
    """Measure what the paper says of its training traces on one round's (monitor.training_trace).

    first_move_step: the first training step at which a joint has moved 0.5 deg from the round's
    start (the paper: "joint position changes stay near zero ... the first 1000 steps");
    commit_step: the first step from which on the round's winner is chosen in at least 90 % of the
    remaining choices (the paper: "after 1500 steps ... joint 1 is selected");
    joints_moved: the joint neurons whose joints moved more than 0.1 deg in the round (E3: "only
    joint 1"); w_end: the joint neurons' values at the end (E3: "saturated at 10"); z: mean and
    sigma (N) of the reward that followed each (joint neuron, direction) choice;
    first_within_eps: the first step whose reading is within eps, where the paper's convergence rule
    (STEP 2 literally) ends the round; the run is the same up to there under either rule;
    z_lag: sums for a least-squares fit of the signed reward sign(df_bal - df) * z of each step on
    the choices (direction, per joint neuron 1-2) made 1..Z_LAGS steps before: eq. 11 credits z to
    the choice one step before, the fit says how much of a choice's effect arrives there.
    """
    first = next((i + 1 for i, t in enumerate(tr) if np.max(np.abs(t["joint_change"])) > math.radians(0.5)), None)
    jc = np.abs(np.asarray(tr[-1]["joint_change"])) if tr else np.zeros(8)
    moved = [j for j in NEURON_JOINTS if jc[list(NEURON_JOINTS[j])].max() > math.radians(0.1)]
    z = {}
    for a, b in zip(tr[:-1], tr[1:]):
        if a["joint"]:
            z.setdefault(f"{a['joint']}{'+' if a['direction'] > 0 else '-'}", []).append(b["z"])
    win = winner(tr[-1]["joint_change"]) if tr else None
    chosen = [t["joint"] for t in tr if t["joint"]]
    commit = None
    for i in range(len(chosen)):
        rest = chosen[i:]
        if sum(1 for j in rest if j == win) >= 0.9 * len(rest):
            commit = i + 1
            break
    within = next((i + 1 for i, t in enumerate(tr) if abs(t["df_bal"] - t["df"]) < eps_n), None)
    x = np.zeros((len(tr), 2))
    for i, t in enumerate(tr):
        if t["joint"] in (1, 2):
            x[i, t["joint"] - 1] = t["direction"]
    rows, ys = [], []
    for i in range(Z_LAGS + 1, len(tr)):
        rows.append(np.concatenate([x[i - lag] for lag in range(1, Z_LAGS + 1)] + [[1.0]]))
        ys.append(np.sign(tr[i]["df_bal"] - tr[i]["df"]) * tr[i]["z"])
    A, y = np.asarray(rows).reshape(-1, 2 * Z_LAGS + 1), np.asarray(ys)
    return {"first_move_step": first, "commit_step": commit, "joints_moved": moved,
            "first_within_eps": within,
            "w_end": [float(x) for x in tr[-1]["w"]] if tr else None,
            "z": {k: [float(np.mean(v)), float(np.std(v)), len(v)] for k, v in sorted(z.items())},
            "z_lag": {"AtA": (A.T @ A).tolist(), "Aty": (A.T @ y).tolist(), "yty": float(y @ y), "n": len(y)}}


def z_lag_fit(stats):
    """Pool the z_lag sums of several rounds; return {joint neuron: [(coefficient, se) per lag 1..]} in N per dq.

    The coefficient is the signed reward that a +dq choice of that joint brings at that lag (the
    right-way choice brings minus it).
    """
    AtA = sum(np.asarray(s["z_lag"]["AtA"]) for s in stats)
    Aty = sum(np.asarray(s["z_lag"]["Aty"]) for s in stats)
    yty = sum(s["z_lag"]["yty"] for s in stats)
    n = sum(s["z_lag"]["n"] for s in stats)
    coef = np.linalg.solve(AtA, Aty)
    resid = (yty - 2 * coef @ Aty + coef @ AtA @ coef) / max(n - len(coef), 1)
    se = np.sqrt(np.diag(np.linalg.inv(AtA)) * resid)
    return {j + 1: [(float(coef[2 * lag + j]), float(se[2 * lag + j])) for lag in range(Z_LAGS)] for j in (0, 1)}


def e1_e2_e3(rep: Report, tmp: Path):
    res = {k: [] for k in ("s3", "s7", "c3_7", "c5", "f5")}
    mons = {}
    runs = pmap(_e1_seed, [(tmp, s, s == rep.seeds[0]) for s in rep.seeds])
    for s, (r3, r7, r37, c5, f5, m) in zip(rep.seeds, runs):
        res["s3"].append(r3[0])
        res["s7"].append(r7[0])
        res["c3_7"].append(r37[0])
        res["c5"].append(c5[0])
        res["f5"].append(f5[0])
        if s == rep.seeds[0]:
            mons = m
        print(f"  seed {s}: 3deg {r3[0]['training_steps']}, 7deg {r7[0]['training_steps']}, "
              f"5deg carried {c5[0]['training_steps']} fresh {f5[0]['training_steps']}", flush=True)
    plot_training(mons["s3"], rep.fig("e1_fig8.png"), "E1 (Fig. 8): first round at PP2 on 3 deg")
    plot_joints(mons["s3"], rep.fig("e1_fig9.png"), "E1 (Fig. 9): joint changes and joint neurons, 3 deg")
    plot_joints(mons["s7"], rep.fig("e2_fig10.png"), "E2 (Fig. 10): first round on 7 deg")
    plot_joints(mons["c5"], rep.fig("e3_fig11.png"), "E3 (Fig. 11): 5 deg with neurons from 3 + 7 deg")

    def steps(k): return [r["training_steps"] for r in res[k]]
    def conv(k): return sum(1 for r in res[k] if r["converged"] and not r["fell"])
    def nfell(k): return sum(1 for r in res[k] if r["fell"])

    def wins(k):
        c = {}
        for r in res[k]:
            j = winner(r["joint_changes_rad"])
            c[j] = c.get(j, 0) + 1
        return ", ".join(f"{NEURON_NAME[j]} {n}/{len(res[k])}" for j, n in sorted(c.items()))

    def paper_steps(k): return [r["trace_stats"]["first_within_eps"] for r in res[k]]

    def approach(k):
        a = [r["approach_rounds"] for r in res[k] if r.get("approach_rounds")]
        if not a:
            return ""           # the default robot: no approach round (docs/climb.md "The approach")
        return (f"first an approach round at PP1 in {len(a)}/{len(res[k])} (the level gait alone falls before PP2), "
                f"{med_range([x[0]['training_steps'] for x in a])} steps, converged {sum(x[0]['converged'] for x in a)}"
                f"/{len(a)}; ")
    n = len(rep.seeds)
    rule = _rule_text()
    xs = med_range([r["cog_x_over_l_start"] for r in res["s3"]])
    xe = med_range([r.get("cog_x_over_l_after") for r in res["s3"]])
    x1 = med_range([r["cog_x_over_l_end"] for r in res["s3"]])
    rep.rows.append(("E1", "static, PP2, 3 deg, first round", "1850 steps (5.18 s); X/L 0.85 -> 1.1; joint 1 wins",
                     f"{med_range(steps('s3'))} steps ({rule}), converged {conv('s3')}/{n}, fell {nfell('s3')}/{n}; "
                     "the paper's rule (first reading within eps) would have stopped at "
                     f"{med_range(paper_steps('s3'))}; "
                     f"X/L {xs} -> {xe} (mean over 1 s held after the round; the last step's single reading {x1}); "
                     f"winner: {wins('s3')}",
                     f"{n} seeds"))
    rep.rows.append(("E2", "static, PP2, 7 deg, first round", "converges (count not given)",
                     f"{med_range(steps('s7'))} steps, converged {conv('s7')}/{n}, fell {nfell('s7')}/{n}; "
                     f"{approach('s7')}paper's rule {med_range(paper_steps('s7'))}; X/L after "
                     f"{med_range([r.get('cog_x_over_l_after') for r in res['s7']])}; "
                     f"winner: {wins('s7')}", f"{n} seeds"))
    rep.rows.append(("E3", "5 deg with neurons from 3 + 7 deg", "550 steps (1.54 s), only joint 1 moves",
                     f"carried {med_range(steps('c5'))} vs fresh {med_range(steps('f5'))} steps "
                     f"(paper's rule: {med_range(paper_steps('c5'))} vs {med_range(paper_steps('f5'))}); "
                     f"converged {conv('c5')}/{n} and {conv('f5')}/{n}, fell {nfell('c5')}/{n} and {nfell('f5')}/{n}; "
                     f"winner carried: {wins('c5')}", f"{n} seeds"))
    rep.sections.append(
        "## E1-E3: static learning at PP2\n\n"
        "![Fig 8](figures/e1_fig8.png)\n![Fig 9](figures/e1_fig9.png)\n"
        "![Fig 10](figures/e2_fig10.png)\n![Fig 11](figures/e3_fig11.png)\n\n"
        "Training steps per seed; h: the hip pair (torso) moved most, else the stance ankle; F: fell, "
        f"-: not converged. Fell: {', '.join(f'{k} {nfell(k)}/{n}' for k in res)}.\n\n"
        "| seed | 3 deg | 7 deg | 7 deg after 3 | 5 deg carried | 5 deg fresh |\n|---|---|---|---|---|---|\n" +
        "\n".join(_row(s, rs) for s, *rs in zip(rep.seeds, res["s3"], res["s7"], res["c3_7"], res["c5"], res["f5"]))
        + "\n")
    rep.e_res = res
    rep.data["per_seed"] = [
        {"seed": sd, **{k: {"steps": res[k][i]["training_steps"], "converged": bool(res[k][i]["converged"]),
                            "fell": bool(res[k][i]["fell"]), "winner": winner(res[k][i]["joint_changes_rad"]),
                            "xl_start": res[k][i]["cog_x_over_l_start"], "xl_end": res[k][i]["cog_x_over_l_end"],
                            "xl_after": res[k][i].get("cog_x_over_l_after"),
                            "xl_after_sd": res[k][i].get("cog_x_over_l_after_sd"),
                            **({"trace_stats": res[k][i]["trace_stats"]} if "trace_stats" in res[k][i] else {})}
                        for k in res}} for i, sd in enumerate(rep.seeds)]
    _e1_claims(rep)


def _e1_claims(rep: Report):
    """E1's and E3's qualitative claims, measured beside the paper's words, and z from the traces."""
    per = rep.data["per_seed"]
    n = len(per)
    first = [p["s3"]["trace_stats"]["first_move_step"] for p in per]
    commit = [p["s3"]["trace_stats"]["commit_step"] for p in per]
    steps = [p["s3"]["steps"] for p in per]
    only_one = sum(1 for p in per if len(p["c5"]["trace_stats"]["joints_moved"]) == 1)
    # a round without a training step (the robot fell on the way to the PP) has no w_end: not saturated
    sat = sum(1 for p in per if max(p["c5"]["trace_stats"]["w_end"] or [0.0]) >= 10.0)
    sat7 = sum(1 for p in per if max(p["c3_7"]["trace_stats"]["w_end"] or [0.0]) >= 10.0)
    zs = {}
    for p in per:
        for k, (m, sd, cnt) in p["s3"]["trace_stats"]["z"].items():
            zs.setdefault(k, []).append((m, sd, cnt))
    zrow = "; ".join(
        f"{NEURON_NAME[int(k[0])]} {k[1]}: mean {np.average([x[0] for x in v], weights=[x[2] for x in v]):+.3f} N, "
        f"sigma {np.average([x[1] for x in v], weights=[x[2] for x in v]):.2f} N ({sum(x[2] for x in v)} steps)"
        for k, v in sorted(zs.items()))
    rep.rows.append(("E1-claims", "E1: joint changes near zero early, joint 1 chosen late; E3: only joint 1 moves, "
                     "its neuron at 10",
                     "near zero for the first ~1000 of 1850 steps, joint 1 chosen after ~1500; after 3 + 7 deg only "
                     "joint 1 moves, saturated",
                     f"E1: first training step with a joint 0.5 deg from the start {med_range(first)} of "
                     f"{med_range(steps)} steps; from step {med_range(commit)} on the winner takes 90 % of the "
                     f"choices; E3 carried: one joint neuron moved in {only_one}/{n} rounds, the winner's w at the "
                     f"threshold 10 in {sat}/{n} (reached on 7 deg after 3 in {sat7}/{n})", f"{n} seeds"))
    rep.rows.append(("z-traces", "z after each choice, E1 training traces (3 deg, first round)",
                     "(not given)", zrow, f"{n} seeds, all training steps"))
    fit = z_lag_fit([p[k]["trace_stats"] for p in per for k in ("s3", "f5")])
    rep.data["z_lag_fit"] = fit
    lag = "; ".join(f"{NEURON_NAME[j]}: " + ", ".join(f"lag {i + 1} {-c:+.3f} +- {se:.3f}"
                                                      for i, (c, se) in enumerate(fit[j])) for j in (1, 2))
    rep.rows.append(("z-lag", "how much of a -dq choice's effect z credits to it (eq. 11: one step later) and to "
                     "the choices after it", "(not given; eq. 11 assumes one step)",
                     f"signed reward sign(df_bal - df) z per -dq choice, N, fitted on the choices {Z_LAGS} steps "
                     f"back: {lag}", f"{n} seeds, fresh rounds on 3 and 5 deg"))


def _row(s, rs):
    return f"| {s} | " + " | ".join(_cell(r) for r in rs) + " |"


def _cell(r):
    tag = " F" if r["fell"] else ("" if r["converged"] else " -")
    return f"{r['training_steps']}{' h' if winner(r['joint_changes_rad']) == 1 else ''}{tag}"


def sensitivity(rep: Report, tmp: Path):
    """Measure what one dq step does to df, against the gauge noise.

    paper-targets: the size of z per step against the noise decides the step counts.
    """
    import yaml
    from sd2_bringup.stack_params import load_stack_params
    base = load_gait("")
    dq = math.radians(0.015)
    out = {}
    for name, joints in (("none", ()), ("hip pitch pair", (0, 4)), ("left ankle pitch", (2,))):
        g = base.copy()
        for j in joints:
            g.pps[2][j] += math.radians(1.0)
        f = tmp / f"sens_{name.replace(' ', '_')}.yaml"
        f.write_text(yaml.safe_dump(g.to_dict()))
        P = load_stack_params(None, {
            "sim_node": {"terrain": "slope", "slope_deg": 3.0,
                         "initial_positions": [float(x) for x in g.pps[2]]},
            "gait_memory": {"gait_file": str(f), "hold_pp": 2, "hold_from_start": True},
            "adaptive_unit": {"mode": "off", "gait_file": str(f)}})
        r = run_episode(P, max_ticks=400, record=True)
        g4 = r.trace["gauges"][100:]
        df = (g4[:, 1] + g4[:, 3]) - (g4[:, 0] + g4[:, 2])
        out[name] = (float(np.mean(df)), float(np.std(df)))
    sigma = out["none"][1]
    rows = []
    for name in ("hip pitch pair", "left ankle pitch"):
        per_step = (out[name][0] - out["none"][0]) * dq / math.radians(1.0)
        rep.data[f"df_per_dq_{name.replace(' ', '_')}_n"] = per_step
        rows.append(f"{name}: {per_step:+.3f} N per dq step")
    rep.data["df_sigma_held_n"] = sigma
    rep.sensitivity = (sigma, rows)
    rep.rows.append(("z", "df change per dq = 0.015 deg vs noise (PP2, 3 deg)",
                     "z per step of the order of the noise (inferred)",
                     "; ".join(rows) + f"; df noise sigma {sigma:.2f} N per setpoint",
                     "held posture +1 deg, 300 setpoints"))


def _literal_seed(job):
    tmp, s = job
    r, _, _, _ = static_round(tmp, 3.0, s, f"lit_{s}", extra={"adaptive_unit": {
        "train_every": 1, "df_window": 1, "disable_swing_ankle": False, "max_training_steps": 6000}})
    return r[0]


def literal(rep: Report, tmp: Path):
    """Run E1 with the paper's schedule taken literally: a training step every setpoint."""
    res = pmap(_literal_seed, [(tmp, s) for s in rep.seeds[:5]])
    conv = sum(1 for r in res if r["converged"] and not r["fell"])
    fell = sum(1 for r in res if r["fell"])
    rep.rows.append(("E1-literal", "as E1, a training step every setpoint, swing ankle enabled",
                     "1850 steps", f"converged {conv}/{len(res)}, fell {fell}/{len(res)}, steps "
                     f"{med_range([r['training_steps'] for r in res])}", f"{len(res)} seeds, max 6000 steps"))


def _downhill_seed(job):
    tmp, s = job
    r3, _, n3, _ = static_round(tmp, 3.0, s, f"d_up_{s}")
    r, _, _, _ = static_round(tmp, -3.0, s, f"d_{s}")
    c, _, _, _ = static_round(tmp, -3.0, s, f"dc_{s}", neurons_in=n3)
    return r[0], c[0]


def downhill(rep: Report, tmp: Path):
    """Run static learning at PP2 on a downhill slope.

    The paper's down pair of direction neurons (ud = 0), fresh neurons and
    carried from 3 deg uphill.
    """
    res, carried = [], []
    for r, c in pmap(_downhill_seed, [(tmp, s) for s in rep.seeds]):
        res.append(r)
        carried.append(c)

    def conv(rs): return sum(1 for r in rs if r["converged"] and not r["fell"])
    n = len(res)
    rep.rows.append(("E1-down", "static, PP2, -3 deg (downhill), first round", "(not in the paper)",
                     f"fresh {med_range([r['training_steps'] for r in res])} steps, converged {conv(res)}/{n}, "
                     f"X/L {med_range([r['cog_x_over_l_start'] for r in res])} -> "
                     f"{med_range([r.get('cog_x_over_l_after') for r in res])} (1 s after); "
                     "after 3 deg uphill training "
                     f"{med_range([r['training_steps'] for r in carried])} steps, converged {conv(carried)}/{n}; "
                     f"fell {sum(r['fell'] for r in res)}/{n} and {sum(r['fell'] for r in carried)}/{n}",
                     f"{n} seeds"))


def _2x2_job(job):
    # One folder per (cell, seed): a static round stores its learned gait there and the next
    # round in the same folder would start from it (labels share their first 20 characters).
    tmp, cell, au, s, max_steps = job
    r, _, _, _ = static_round(tmp, 3.0, s, f"x22_cell{cell}_{s}",
                              extra={"adaptive_unit": {**au, "max_training_steps": max_steps}})
    r = r[0]
    return {"seed": s, "steps": int(r["training_steps"]), "fell": bool(r["fell"]),
            "converged": bool(r["converged"]) and not r["fell"], "xl_end": r["cog_x_over_l_end"],
            "xl_after": r.get("cog_x_over_l_after")}


def schedule_2x2(rep: Report, tmp: Path):
    """E1's schedule as a 2x2: a step every setpoint or every 4, swing ankle enabled or not (docs/servo.md)."""
    import schedule_2x2 as x22
    jobs = [(tmp, i, au, s, x22.MAX_STEPS) for i, (_, au) in enumerate(x22.CELLS) for s in rep.seeds]
    out = pmap(_2x2_job, jobs)
    n = len(rep.seeds)
    cells = [{"label": label, "runs": out[i * n:(i + 1) * n]} for i, (label, _) in enumerate(x22.CELLS)]
    rep.data["cells"] = cells
    text = x22.section(cells, rep.seeds).replace(x22.BEGIN, "").replace(x22.END, "").strip()
    text = text.replace("Written by `scripts/schedule_2x2.py`", "Measured")
    summary = "; ".join(f"{c['label']}: converged {sum(r['converged'] for r in c['runs'])}/{n}, "
                        f"fell {sum(r['fell'] for r in c['runs'])}/{n}" for c in cells)
    rep.rows.append(("E1-2x2", "E1's schedule: every setpoint vs every 4, swing ankle enabled vs disabled",
                     "every setpoint (swing ankle enabled in static learning)", summary, f"{n} seeds per cell"))
    rep.sections.append("## E1's schedule as a 2x2\n\n" + text + "\n")


def _e4_seed(job):
    tmp, s, keep = job
    rounds, mons, _, _ = static_round(tmp, 3.0, s, f"e4_{s}", rounds=5)
    return rounds, (mons[-1] if keep else None)


def e4(rep: Report, tmp: Path):
    per_round = []   # seed -> list of round dicts
    last_mon = None
    for s, (rounds, mon) in zip(rep.seeds, pmap(_e4_seed, [(tmp, s, s == rep.seeds[0]) for s in rep.seeds])):
        per_round.append(rounds)
        if s == rep.seeds[0]:
            last_mon = mon
    plot_training(last_mon, rep.fig("e4_fig12.png"), "E4 (Fig. 12): fifth round, 3 deg")
    lines = []
    for i in range(5):
        st = [rs[i]["training_steps"] for rs in per_round if len(rs) > i]
        mod = [sum(abs(x) for x in rs[i]["joint_changes_deg"]) for rs in per_round if len(rs) > i]
        xla = [rs[i].get("cog_x_over_l_after") for rs in per_round if len(rs) > i]
        lines.append(f"| {i + 1} | {med_range(st)} | {med_range(mod)} | {med_range(xla)} |")
    classes = {}
    for rs in per_round:
        j = winner(rs[-1]["joint_changes_rad"])
        cls = "torso bent (hip pair)" if j == 1 else "ankle adjusted"
        classes[cls] = classes.get(cls, 0) + 1
    st5 = [rs[-1]["training_steps"] for rs in per_round if len(rs) == 5]
    rep.data["per_seed"] = [{"seed": s, "steps_by_round": [r["training_steps"] for r in rs],
                             "xl_after_by_round": [r.get("cog_x_over_l_after") for r in rs],
                             "converged_by_round": [bool(r["converged"]) and not r["fell"] for r in rs],
                             "fell_round": next((i + 1 for i, r in enumerate(rs) if r["fell"]), None)}
                            for s, rs in zip(rep.seeds, per_round)]
    fell4 = sum(1 for p in rep.data["per_seed"] if p["fell_round"] is not None)
    rep.rows.append(("E4", "five rounds at 3 deg, neurons kept", "5th round 0.42 s (~150 steps); two posture classes",
                     f"5th round {med_range(st5)} steps; final posture: " +
                     ", ".join(f"{k} {v}/{len(per_round)}" for k, v in classes.items()) +
                     f"; fell {fell4}/{len(per_round)}", f"{len(rep.seeds)} seeds"))
    rep.sections.append("## E4: five rounds (Fig. 12)\n\n![Fig 12](figures/e4_fig12.png)\n\n"
                        f"{len(per_round)} seeds, {fell4} fell. Each round has its own noise seeds "
                        "(sd2_common.params.round_seed), so rounds 3-5 are not replays.\n\n"
                        f"Static rounds end by the {_rule_text()[6:]}.\n\n"
                        "| round | training steps, median [range] | total joint modification, deg | "
                        "X/L, mean over 1 s after the round |\n|---|---|---|---|\n"
                        + "\n".join(lines) + "\n\nPer seed, training steps by round:\n\n"
                        + "\n".join(_e4_line(p) for p in rep.data["per_seed"]) + "\n")


def _e4_line(p):
    return f"- seed {p['seed']}: {p['steps_by_round']}" + (
        f" (fell in round {p['fell_round']})" if p["fell_round"] else "")


E5_STAGES = [7.0, 10.0, 13.0, 16.0, 20.0]


def _e5_seed(job):
    tmp, s = job
    gait_file = ""
    neurons = None
    log = []
    for i, slope in enumerate(E5_STAGES):
        extra = {}
        if gait_file:
            q0 = load_gait(gait_file).pps[2]
            extra = {"gait_memory": {"gait_file": gait_file, "hold_from_start": True},
                     "adaptive_unit": {"gait_file": gait_file, "settle_setpoints": 36},
                     "sim_node": {"initial_positions": [float(x) for x in q0]}}
        rounds, mons, n_out, res = static_round(tmp, slope, s, f"e5_{s}_{i}", neurons_in=neurons, extra=extra)
        r = rounds[0]
        log.append((slope, r["training_steps"], r["converged"], r["fell"]))
        if r["fell"] or not r["converged"]:
            break
        neurons = n_out
        g = res[0].walker.current_gait
        gait_file = str(tmp / f"e5_{s}_{i}" / "learned_pp2.yaml")
        import yaml
        # the next stage walks it as its designed gait (a gait library's level gait is not a learned one)
        g.learned, g.name = False, f"e5_stage{i}_pp2"
        d = g.to_dict()
        with open(gait_file, "w") as f:
            yaml.safe_dump(d, f)
    return log


def e5(rep: Report, tmp: Path):
    """Run E5, 20 deg: the slope raised in stages.

    Each stage is placed directly in the PP2 learned on the previous one
    (the level gait cannot stand on 20 deg).
    """
    stages = E5_STAGES
    outcome = pmap(_e5_seed, [(tmp, s) for s in rep.seeds[:3]])
    for s, log in zip(rep.seeds, outcome):
        print(f"  E5 seed {s}: {log}", flush=True)
    reached = [max((st for st, _, c, f in log if c and not f), default=None) for log in outcome]
    rep.rows.append(("E5", "trained robot on 20 deg", "stabilised quickly",
                     "highest slope converged: " + ", ".join(str(x) for x in reached) +
                     f"; fell at the next stage {sum(1 for log in outcome if log and log[-1][3])}/{len(outcome)}",
                     f"stages {stages}, each from the previous stage's learned PP2, {len(outcome)} seeds"))
    rep.sections.append("## E5: 20 deg\n\nStages " + ", ".join(f"{x:g}" for x in stages) +
                        " deg; each stage starts with the robot placed in the PP2 posture learned on the previous "
                        "stage (neurons carried). Per seed (slope, steps, converged, fell):\n\n" +
                        "\n".join(f"- seed {s}: {log}" for s, log in zip(rep.seeds, outcome)) + "\n")


E6_SLOPE = 5.0
STEP = 2000          # setpoints per step (one E6 round)


def _distance(tr, level):
    """Mean |X/L - level X/L| over the setpoints of one step (the paper's Fig. 14 distance)."""
    return float(np.nanmean(np.abs(tr - level[:len(tr)])))


def _level_walk(job):
    """X/L trace of one level step (E6's noise floor: the same distance between two level walks)."""
    tmp, s = job
    a = scenario_args("level-walk", steps=1, seed=s)
    ep = next(episodes(a, tmp / f"lvl_{s}"))
    r = run_episode(ep.params, max_ticks=STEP + 100, stop_steps=1, record=True)
    g = r.trace["gauges"][:STEP]
    return xl_trace(r.trace)[:STEP], (g[:, 1] + g[:, 3]) - (g[:, 0] + g[:, 2])


def _walking_noise(dfa, dfb):
    """Return the df noise while walking: sigma per setpoint and of z (2-setpoint means 4 apart), N.

    From two level walks with different seeds: their difference at the same setpoint is noise
    only (the gait is the same), with sigma * sqrt(2).
    """
    e = (dfa - dfb) / math.sqrt(2.0)
    m = np.array([e[i - 2:i].mean() for i in range(4, len(e), 4)])
    return float(np.std(e)), float(np.std(np.diff(m)))


def _e6_seed(job):
    """One seed of E6: round 1 level, round 2 slope without learning, then n_learn learning rounds.

    neurons 'static': start from neurons trained statically at PP2 on 3 then 7 deg (the
    paper's second pseudo-dynamic experiment); None: fresh (all zero).
    """
    tmp, s, n_learn, keep, neurons = job
    out = tmp / f"e6_{neurons or 'fresh'}_{s}"
    out.mkdir(parents=True, exist_ok=True)
    neurons_in = None
    if neurons == "static":
        _, _, n3, _ = static_round(tmp, 3.0, s, f"e6s3_{s}")
        _, _, neurons_in, _ = static_round(tmp, 7.0, s, f"e6s37_{s}", neurons_in=n3)
    a = scenario_args("pseudo-dynamic", slope=E6_SLOPE, rounds=n_learn + 2, seed=s, neurons_in=neurons_in)
    recs = run_scenario(list(episodes(a, out)), record=True)
    level = xl_trace(recs[0].trace)[:STEP]
    traces = [level] + ([xl_trace(recs[1].trace)[:STEP]] if len(recs) > 1 else [])
    if len(recs) > 2:
        x = xl_trace(recs[2].trace)
        traces += [x[i * STEP:(i + 1) * STEP] for i in range(len(x) // STEP)]   # complete rounds only
    d = [_distance(tr, level) for tr in traces]
    last = recs[-1].summary
    fell_round = None
    if last["fell"]:
        fell_round = len(recs) if len(recs) <= 2 else 3 + int(last["steps_completed"])
    hip = None
    if len(recs) > 2:
        m = recs[2].walker      # corrections baked into the PPs at the end (store_learned)
        hip = [round(float(np.degrees(x)), 2) for x in (m.current_gait.pps - m.library.level_gait.pps)[:, 0]]
    setpoints = [r.trace["setpoint"] for r in recs] if keep else None
    return {"seed": s, "distance_by_round": d, "fell_round": fell_round,
            "fall_reason": last["fall_reason"] if last["fell"] else None, "hip_correction_deg_by_pp": hip,
            "steps_learned": int(recs[2].summary["steps_completed"]) if len(recs) > 2 else 0}, \
        (traces if keep else None), setpoints


def _median_with_falls(per, i):
    """Median over all seeds of round i's distance; a seed that fell before it counts as +inf."""
    return statistics.median([p["distance_by_round"][i] if len(p["distance_by_round"]) > i else math.inf
                              for p in per])


def _rounds_to_half(p):
    """Learning rounds until the distance is at most half of round 2's (None: never)."""
    d = p["distance_by_round"]
    return next((i - 1 for i in range(2, len(d)) if d[i] <= 0.5 * d[1]), None)


def _fmt(x):
    return "fell" if x is None or x == math.inf else f"{x:.3f}"


def e6(rep: Report, tmp: Path, n_learn: int = 20):
    seeds = rep.seeds
    jobs = [(tmp, s, n_learn, s == seeds[0], None) for s in seeds]
    n_static = min(len(seeds), 5)
    jobs += [(tmp, s, n_learn, False, "static") for s in seeds[:n_static]]
    res = pmap(_e6_seed, jobs)
    per = [r[0] for r in res[:len(seeds)]]
    per_static = [r[0] for r in res[len(seeds):]]
    traces, setpoints = res[0][1], res[0][2]
    # noise floor: the distance between seed s's level walk (E6 round 1) and one with seed s + 1000
    floors = pmap(_level_walk, [(tmp, s + 1000) for s in seeds])
    levels = pmap(_level_walk, [(tmp, s) for s in seeds])
    floor_d = [_distance(b[0], a[0]) for a, b in zip(levels, floors)]
    noise_floor = statistics.median(floor_d)
    walk_noise = [_walking_noise(a[1], b[1]) for a, b in zip(levels, floors)]
    rep.data["walking_df_sigma_n"] = statistics.median(w[0] for w in walk_noise)
    rep.data["walking_z_sigma_n"] = statistics.median(w[1] for w in walk_noise)
    for p, f in zip(per, floor_d):
        p["noise_floor"] = f
        print(f"  E6 seed {p['seed']}: fell {p['fell_round']}, "
              f"distance {[round(x, 3) for x in p['distance_by_round']]}", flush=True)
    for p in per_static:
        print(f"  E6 static-neurons seed {p['seed']}: fell {p['fell_round']}, "
              f"distance {[round(x, 3) for x in p['distance_by_round']]}", flush=True)
    n_rounds = n_learn + 2
    med = [_median_with_falls(per, i) for i in range(n_rounds)]
    fell = [p for p in per if p["fell_round"] is not None]
    ratios = [p["distance_by_round"][-1] / p["distance_by_round"][1]
              if p["fell_round"] is None else math.inf for p in per]
    rep.data.update({"per_seed": per, "noise_floor": noise_floor, "noise_floor_by_seed": floor_d,
                     "median_distance_by_round": [None if x == math.inf else x for x in med],
                     "static_neurons": {"per_seed": per_static,
                                        "rounds_to_half": [_rounds_to_half(p) for p in per_static],
                                        "rounds_to_half_fresh": [_rounds_to_half(p) for p in per[:n_static]]},
                     "n_learning_rounds": n_learn, "slope_deg": E6_SLOPE})
    # figures: the first seed

    def k(a):
        return np.convolve(a, np.ones(25) / 25, mode="same")
    curves = [(k(traces[0]), "k-.", "round 1: level")]
    if len(traces) > 1:
        curves.append((k(traces[1]), "-", "round 2: 5 deg, no learning"))
    curves += [(k(traces[rnd + 1]), "-", f"after {rnd} learning rounds") for rnd in (10, 20) if len(traces) > rnd + 1]
    plots.plot_curves(curves, rep.fig("e6_fig14.png"),
                      f"E6 (Fig. 14): pseudo-dynamic learning on 5 deg, seed {seeds[0]}",
                      ylabel="X/L (25-setpoint moving average)")
    if len(setpoints) > 2:
        lv = setpoints[0][:STEP]
        sp = setpoints[2]
        last = sp[-STEP:] if len(sp) >= STEP else sp
        plots.plot_gait_overlay({1: (np.arange(len(last)), last, "last learning round on 5 deg")},
                                rep.fig("e6_fig15.png"), reference={0: (np.arange(len(lv)), lv, "level gait")},
                                title="E6 (Fig. 15): the gait after pseudo-dynamic learning")
    n = len(per)
    fin = med[-1]
    rep.rows.append(("E6", "pseudo-dynamic, 5 deg, round 1 level, round 2 slope, then learning",
                     "trace approaches the level trace after 10 and 20 rounds",
                     f"median distance of the X/L trace from the level trace: round 2 {_fmt(med[1])}, "
                     f"after 10 rounds {_fmt(med[11]) if n_rounds > 11 else '-'}, after {n_learn} rounds "
                     f"{_fmt(fin)} (median final/round-2 ratio {_fmt(statistics.median(ratios))}); noise floor "
                     f"{noise_floor:.3f} (two level walks); fell {len(fell)}/{n}", f"{n} seeds"))
    rth_s = rep.data["static_neurons"]["rounds_to_half"]
    rth_f = rep.data["static_neurons"]["rounds_to_half_fresh"]
    rep.rows.append(("E6-static", "the same from statically trained neurons (PP2, 3 + 7 deg)",
                     "faster than from untrained neurons (no number)",
                     "learning rounds to half of round 2's distance, per seed, from static neurons vs fresh: " +
                     ", ".join(f"{r1 if r1 is not None else '-'} vs {r2 if r2 is not None else '-'}"
                               for r1, r2 in zip(rth_s, rth_f)) +
                     f"; fell {sum(1 for p in per_static if p['fell_round'] is not None)}/{len(per_static)}",
                     f"{len(per_static)} seeds"))
    rows = []
    for p in per:
        d = p["distance_by_round"]
        rows.append(f"| {p['seed']} | {_fmt(d[1]) if len(d) > 1 else 'fell'} | "
                    f"{_fmt(d[11]) if len(d) > 11 else 'fell'} | "
                    f"{_fmt(d[-1]) if p['fell_round'] is None else 'fell'} | "
                    f"{_fmt(d[-1] / d[1]) if p['fell_round'] is None else 'fell'} | {p['noise_floor']:.3f} | "
                    f"{p['fell_round'] or '-'} | {p['fall_reason'] or '-'} | "
                    f"{_rounds_to_half(p) if _rounds_to_half(p) is not None else '-'} |")
    srows = []
    for p, r2 in zip(per_static, rth_f):
        d = p["distance_by_round"]
        srows.append(f"| {p['seed']} | {_fmt(d[1]) if len(d) > 1 else 'fell'} | "
                     f"{_fmt(d[-1]) if p['fell_round'] is None else 'fell'} | {p['fell_round'] or '-'} | "
                     f"{_rounds_to_half(p) if _rounds_to_half(p) is not None else '-'} | "
                     f"{r2 if r2 is not None else '-'} |")
    rep.sections.append(
        "## E6: pseudo-dynamic learning (Figs. 14-15)\n\n![Fig 14](figures/e6_fig14.png)\n"
        "![Fig 15](figures/e6_fig15.png)\n\n"
        f"{n} seeds, {len(fell)} fell. Distance: mean |X/L - X/L of the same seed's level walk (round 1)| over "
        "the 2000 setpoints of a round (gauges, eqs. 1-3). Noise floor: the same distance between two level walks "
        f"with different seeds (s and s + 1000), median {noise_floor:.3f}. A seed that fell counts as a failure "
        "(+inf) in every median. df noise while walking (the same two level walks): sigma "
        f"{rep.data['walking_df_sigma_n']:.2f} N per setpoint, z between training steps 4 setpoints apart on "
        f"2-setpoint means {rep.data['walking_z_sigma_n']:.2f} N.\n\n"
        "| seed | round 2 (slope, no learning) | after 10 learning rounds | after "
        f"{n_learn} | final / round 2 | noise floor | fell in round | cause | learning rounds to half |\n"
        "|---|---|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n\n"
        "Median over all seeds by round (1 level, 2 slope without learning, 3.. learning): " +
        ", ".join(f"{i + 1}: {_fmt(x)}" for i, x in enumerate(med)) + "\n\n"
        "Hip pitch correction at the end, deg per PP 0-7 (seed: values): " +
        "; ".join(f"{p['seed']}: {p['hip_correction_deg_by_pp']}" for p in per) + "\n\n"
        f"### From statically trained neurons ({len(per_static)} seeds, "
        f"{sum(1 for p in per_static if p['fell_round'] is not None)} fell)\n\n"
        "Neurons from static learning at PP2 on 3 deg, then 7 deg (as E3), loaded before round 3; the other PPs "
        "start untrained.\n\n"
        f"| seed | round 2 | after {n_learn} | fell in round | learning rounds to half, static neurons | "
        "... fresh neurons |\n|---|---|---|---|---|---|\n" + "\n".join(srows) + "\n")


def notes(store) -> str:
    """Write the discussion after the table, every number from the store (nothing hand-copied)."""
    out = ["## How to read this against the paper", ""]
    e1 = store.get("E1", {}).get("per_seed")
    z = store.get("Z", {})
    if e1:
        n = len(e1)
        s3 = [p["s3"]["steps"] for p in e1]
        hip3 = sum(1 for p in e1 if p["s3"]["winner"] == 1)
        out += [f"**Units of time.** The setpoint period is 28 ms, as the paper states; its own conversions "
                "(1850 steps = 5.18 s, 550 = 1.54 s) imply 2.8 ms. A static training step here is 4 setpoints "
                f"(112 ms), so step counts compare with the paper's, seconds do not: the median first round on "
                f"3 deg, {statistics.median(s3):g} steps, is {statistics.median(s3) * 0.112:.1f} s.", "",
                "**Which joint is \"joint 1\", and the two posture classes.** Joint neurons here: 1 the hip "
                "pitch pair (torso), 2 and 3 the ankles. The paper's figures number the hips 2 and 3, so its "
                f"\"joint 1\" is an ankle. In the first 3 deg round the stance ankle moved most in {n - hip3} of "
                f"{n} seeds and the hip pair in {hip3}: the paper's \"ankle adjusted\" and \"torso bent\" "
                "classes, fixed by the joint first rewarded.", ""]
        c5 = [p["c5"]["steps"] for p in e1]
        f5 = [p["f5"]["steps"] for p in e1]
        c5h = [p["c5"]["steps"] for p in e1 if p["c5"]["winner"] == 1]
        c5a = [p["c5"]["steps"] for p in e1 if p["c5"]["winner"] != 1]
        f5a = [p["f5"]["steps"] for p in e1 if p["f5"]["winner"] != 1]
        line = (f"**Carried neurons (E3).** Carried from 3 + 7 deg the 5 deg round takes {med_range(c5)} steps, "
                f"fresh {med_range(f5)}. A carried round moves only the joint the 3 deg round locked (its joint "
                "and direction neurons reach the threshold 10 on 7 deg and are never updated again, eqs. 12-13), "
                "so it runs at that joint's minimum: ")
        if c5a:
            line += f"{med_range(c5a)} steps when the ankle was locked ({len(c5a)} seeds)"
        if c5h:
            line += (f"{', ' if c5a else ''}{med_range(c5h)} when the hip pair was ({len(c5h)} seeds), "
                     "because the torso must bend about twice as far as the ankle turns for the same COG shift "
                     "(model README, torso authority)")
        fit = store.get("E1", {}).get("z_lag_fit")
        lagtxt = ""
        if fit:
            fit = {int(k): v for k, v in fit.items()}
            share = [-fit[2][i][0] for i in range(len(fit[2]))]
            lagtxt = (" Why the first round is a lottery: eq. 11 credits z to the choice one step before, but on "
                      "this robot a -dq of the stance ankle changes the signed reward by " +
                      ", ".join(f"{x:+.3f}" for x in share) + " N at 1.." + str(len(share)) +
                      " steps later (z-lag row): the servo and the body take longer than a training step to "
                      "show a change in df, so a choice is mostly rewarded for its predecessors' effects, and "
                      "while the unit still alternates the reward does not tell the joints apart; the joint that "
                      "happens to be chosen in a run collects the telescoping z and locks.")
        line += ((f". Fresh rounds that find the ankle take {med_range(f5a)}." if f5a else ".") +
                 f"{lagtxt} So carried neurons are "
                 "faster than "
                 "fresh ones for the same joint, but a network locked on the hip pair is slower than a fresh one "
                 "that happens to pick the ankle: with the new model the median comparison of a few seeds depends "
                 "on which joint the seeds' 3 deg rounds locked. The z rows show why the unit cannot tell the "
                 "joints apart early: their rewards per step differ by less than the noise.")
        out += [line, ""]
    if z.get("df_sigma_held_n") is not None:
        out += [f"**z against the noise.** Held at PP2 on 3 deg (deadband PI, docs/servo.md) df has sigma "
                f"{z['df_sigma_held_n']:.2f} N per setpoint; one dq (0.015 deg) of the hip pair changes it by "
                f"{z['df_per_dq_hip_pitch_pair_n']:+.3f} N, of the stance ankle by "
                f"{z['df_per_dq_left_ankle_pitch_n']:+.3f} N, so a round needs many steps to tell a right from "
                "a wrong direction. eps (1 N) is below the noise, so single readings fall within eps while the "
                "posture is still off: a static round ends when the mean df error of its last 10 training steps "
                "is within eps (converge_rule window, the climb's rule); the paper's rule, the first reading "
                "within eps, is kept as converge_rule paper and its count is given beside (the runs are the same "
                "up to that step). End X/L is the mean over the 1 s the PP is held after the round.", ""]
    e6 = store.get("E6")
    if e6 and e6.get("per_seed"):
        per = e6["per_seed"]
        fell = sum(1 for p in per if p["fell_round"] is not None)
        med = e6["median_distance_by_round"]
        ratios = [p["distance_by_round"][-1] / p["distance_by_round"][1] if p["fell_round"] is None
                  else math.inf for p in per]
        out += [f"**Pseudo-dynamic learning (E6).** While walking the PI never rests in its in-position "
                f"deadband: df has sigma {e6['walking_df_sigma_n']:.2f} N per setpoint (two level walks with "
                f"different seeds), and z between training steps 4 setpoints apart {e6['walking_z_sigma_n']:.2f} "
                "N, against a few tenths of a newton per dq; z between two steps also carries the change of the "
                "slope walk's df along the phase, which the level trace does not remove. Trained per step, the "
                "direction neurons were rewarded by noise and the saturation (s = 0 at 10) froze random "
                "directions. So E6 makes one training step per PP per round, on the mean df of the paper's "
                "window (the first half of the phase) against the level walk's mean over the same setpoints, "
                "rewarded one round later by the same PP's window (memory_per_pp), with dq = 1 deg (the window "
                "allows 125 x 0.02 = 2.5 deg per round at the paper's rate); the correction of the hip pair is "
                "held over the whole window the next round (pd_store hold_blend) so the reward sees all of it; "
                "the ankles are off (docs/adaptive_unit.md says why). Eqs. 5-13 are unchanged. Result: median "
                f"distance {_fmt(med[1])} in round 2, {_fmt(med[-1])} after {e6['n_learning_rounds']} learning "
                f"rounds (median ratio {_fmt(statistics.median(ratios))}), noise floor {e6['noise_floor']:.3f} "
                f"(twice it: {2 * e6['noise_floor']:.3f}); {fell} of {len(per)} seeds fell.", ""]
        st = e6.get("static_neurons", {})
        if st.get("per_seed"):
            pairs = [(a, b) for a, b in zip(st["rounds_to_half"], st["rounds_to_half_fresh"])
                     if a is not None and b is not None]
            faster = sum(1 for a, b in pairs if a < b)
            same = sum(1 for a, b in pairs if a == b)
            out += [f"**From statically trained neurons.** Only PP2 was trained statically (3 then 7 deg), and "
                    "E6 trains the hip pair only, so the carried neurons help only where the static rounds "
                    f"chose the hip pair: rounds to half the round-2 distance were fewer in {faster}, equal in "
                    f"{same} of {len(pairs)} paired seeds (per seed in the E6 section). The paper reports "
                    "faster learning without a number.", ""]
    return "\n".join(out)


def write_report(rep: Report, wall: float, notes: str):
    path = rep.out / "reproduction.md"
    done = [k for k in rep.ORDER if k in rep.store]
    total = sum(rep.store[k]["wall_s"] for k in done)
    lines = ["# Reproducing Salatian, Yi & Zheng (1997) on the simulated SD-2", "",
             "Written by `scripts/reproduce_paper.py` " +
             f"({total:.0f} s of computing on this machine; seeds per experiment in the last column). "
             "Each experiment runs the project's cores through the batch runner, which the lockstep ROS "
             "graph reproduces bit for bit (tests/test_stack.py). Median [range] over seeds.", "",
             "| # | experiment | paper | measured | runs |", "|---|---|---|---|---|"]
    for k in done:
        lines += [f"| {a} | {b} | {c} | {d} | {e} |" for a, b, c, d, e in rep.store[k]["rows"]]
    lines += ["", notes, ""]
    for k in done:
        lines += rep.store[k]["sections"]
    tmp = path.with_suffix(".md.tmp")
    tmp.write_text("\n".join(lines) + "\n")
    os.replace(tmp, path)
    print(f"wrote {path}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--only", default="E0,Z,E1,2X2,DOWN,LIT,E4,E5,E6",
                    help="comma list of E0, Z (sensitivity), E1 (E1-E3), 2X2 (E1's schedule), DOWN (downhill), "
                         "LIT (paper-literal schedule), E4, E5, E6")
    ap.add_argument("--out", default=str(ROOT / "docs"),
                    help="folder for reproduction.md, reproduction.json and figures/ (default docs/)")
    ap.add_argument("--jobs", type=int, default=1,
                    help="worker processes for the independent runs (default 1: this process; 0: all cores)")
    ap.add_argument("--ray", nargs="?", const=LOCAL_RAY, default=None, metavar="ADDRESS",
                    help="the independent runs as Ray tasks: a local instance, or the cluster at ADDRESS")
    a = ap.parse_args(argv)
    if a.jobs < 0:
        ap.error("--jobs must be >= 0")
    POOL.update(jobs=a.jobs or None, ray=a.ray)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rep = Report(list(range(a.seeds)), out)
    only = {x.strip().upper() for x in a.only.split(",")}
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory() as td:
        tmp = Path(td)
        for name, fn in (("E0", e0), ("Z", sensitivity), ("E1", e1_e2_e3), ("2X2", schedule_2x2),
                         ("DOWN", downhill), ("LIT", literal), ("E4", e4), ("E5", e5), ("E6", e6)):
            if name in only:
                print(f"{name} ...", flush=True)
                t1 = time.monotonic()
                rep.begin(name)
                fn(rep, tmp)
                rep.end(time.monotonic() - t1)
                rep.save()
    write_report(rep, time.monotonic() - t0, notes(rep.store))
    return 0


if __name__ == "__main__":
    sys.exit(main())
