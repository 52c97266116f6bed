"""The graph's cores in one loop, for fast sweeps and the paper's experiments.

No ROS here.

Per tick k, in the order the lockstep graph runs them:
    sim publishes the observation of t_k
    adaptive unit: on_tick(gauges(t_k), gait state of t_{k-1}) -> correction
    gait memory:   tick(correction) -> setpoint(t_k), gait state(t_k)
    PI:            compute(setpoint(t_k), q(t_k), dt) -> command(t_k)
    sim:           step(command) -> observation of t_{k+1}
The nodes call these same functions with the same float64 values (CDR
carries them exactly), so a lockstep graph run makes the same decisions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, Optional

import numpy as np

from sd2_common.tilt import through_quaternion
from sd2_control.config import gait_from_params, pi_from_params
from sd2_control.gait import store_learned_gait
from sd2_learning.config import au_from_params
from sd2_sim.config import sim_setup
from sd2_sim.visual import FrameRecorder

from .monitor import POST_ROUND_SETPOINTS, RunMonitor


@dataclass
class EpisodeResult:
    summary: dict
    monitor: RunMonitor
    driver: Any
    walker: Any               # the gait walker (sd2_control.gait.GaitWalker) as the episode left it
    trace: dict = field(default_factory=dict)
    stop_reason: str = ""     # as the launcher's: fell, steps, converged, max_training_steps, max_sim_time

    @property
    def memory(self) -> Any:
        """Return the walker under its former name (code written before the gait library/walker split)."""
        return self.walker


def run_episode(params: Mapping[str, Mapping[str, Any]], max_ticks: int,
                stop_steps: Optional[int] = None, record: bool = False,
                progress: Optional[Callable[[int, RunMonitor], None]] = None,
                round_number: int = 1, monitor: Optional[RunMonitor] = None,
                bag: Any = None,
                observer: Optional[Callable[[int, Any, Any, Any], None]] = None) -> EpisodeResult:
    """One episode (a walk, or one static-learning round) of the cores.

    params: {'sim_node': {...}, 'pi_controller': {...}, 'gait_memory': {...},
    'adaptive_unit': {...}} exactly as in the nodes' YAML files.
    Stops on a fall, after stop_steps complete steps (of this episode's
    gait), when a static round is over, or after max_ticks. record=True keeps
    per-tick arrays. monitor: a RunMonitor to go on feeding (a scenario of
    several episodes, as the launcher's one monitor sees them); default a new one.
    bag: a batch_bag.BatchBag to write the graph's topics into (None: no bag).
    observer: called as observer(k, sim, obs, gait_state_prev) on every tick,
    before the cores act (scripts/climb_trace.py logs contacts with it).
    """
    gm_p, walker = gait_from_params(params.get("gait_memory"))
    setup = sim_setup(params.get("sim_node"), q0_default=walker.current_gait.pps[0])
    sim = setup.simulator()
    obs = sim.reset(setup.terrain, setup.q0, setup.x0, seed=setup.seed)
    video = FrameRecorder.from_params(setup.params, setup.robot.control_period)
    pi_p, pi, _ = pi_from_params(params.get("pi_controller"))
    au_p, driver = au_from_params(params.get("adaptive_unit"))
    dt = float(pi_p["control_period"])
    # the roll reflex reads the inclinometer as the adaptive unit node decodes it from /imu
    tilt_in = driver.config.reads_tilt
    if tilt_in and not setup.params["publish_imu"]:
        raise ValueError("adaptive_unit reads /imu (climb with su_roll_reflex) but sim_node's publish_imu is "
                         "false: the graph would wait for it; set publish_imu true or su_roll_reflex false")
    t0 = float(setup.params["time_offset"])
    # Time as the graph stamps it: integer ns, offset + k * period (no float drift).
    offset_ns = int(round(t0 * 1e9))
    period_ns = int(round(setup.robot.control_period * 1e9))
    n = walker.setpoints_per_phase
    monitor = RunMonitor(n) if monitor is None else monitor
    level = walker.library.level_gait
    monitor.set_reference(level.x_over_l_level, level.support_margin_level_m)
    if driver.config.mode == "static":
        monitor.start_round(round_number, driver.config.pp, t0)
    elif driver.config.mode == "pseudo_dynamic":
        monitor.start_round(round_number, -1, t0)
    rec: dict[str, list] = {k: [] for k in ("t", "gauges", "q", "setpoint", "phase", "index", "joint", "z")}
    gs_prev = None
    stop_reason = "max_sim_time"
    done_k = -1         # tick of a static round's last training step
    if bag is not None:
        bag.begin_episode(setup.params, gm_p, driver.config.mode)
    for k in range(max_ticks):
        ns = offset_ns + k * period_ns
        t = ns * 1e-9
        video.on_tick(k, sim)     # the frame of the state published at t, as the sim node renders it
        if bag is not None:
            bag.sim_state(ns, k, obs, sim)
        if observer is not None:
            observer(k, sim, obs, gs_prev)
        monitor.on_tick(t, obs.gauges, gs_prev, obs.fell, obs.fall_reason)
        if monitor.wants_ground_truth(gs_prev):
            gt = sim.ground_truth()
            monitor.on_support_margin(t, gt.support_margin, gt.torso_yaw)
        if obs.fell:
            stop_reason = "fell"
            break
        if stop_steps is not None and gs_prev is not None and gs_prev.step_count >= stop_steps:
            stop_reason = "steps"
            break
        if driver.done and (not monitor.post_round_pending() or k - done_k > POST_ROUND_SETPOINTS + 2):
            # The round's last training step was made and its correction is in the gait
            # memory; the PP was held for 1 s more (the round's end X/L, RunMonitor). The
            # launcher stops the graph the same way.
            stop_reason = "converged" if driver.converged else "max_training_steps"
            break
        res = driver.on_tick(obs.gauges, gs_prev, obs.effort, through_quaternion(obs.tilt) if tilt_in else None)
        dec = res.decision
        if bag is not None:
            bag.adaptive_unit(ns, res)
        if dec is not None:
            monitor.on_training_step(t, obs.gauges, gs_prev.phase, dec,
                                     converged=res.round_converged if (res.round_over or res.done) else None,
                                     round_over=res.done or res.round_over)
        q_sp, gs = walker.tick(res.correction_pp, res.correction_delta,
                               res.correction_mode or "static", res.request, res.request_pp)
        if bag is not None:
            bag.gait(ns, q_sp, gs)
        if driver.done and done_k < 0:
            done_k = k
        cmd = pi.compute(q_sp, obs.q, dt)
        if bag is not None:
            bag.command(ns, cmd)
        if record:
            rec["t"].append(t)
            rec["gauges"].append(obs.gauges.copy())
            rec["q"].append(obs.q.copy())
            rec["setpoint"].append(q_sp.copy())
            rec["phase"].append(gs.phase)
            rec["index"].append(gs.setpoint_index)
            rec["joint"].append(dec.joint if dec is not None else 0)
            rec["z"].append(dec.z if dec is not None else math.nan)
        obs = sim.step(cmd)
        gs_prev = gs
        if progress is not None and k % 250 == 0:
            progress(k, monitor)
    # What the nodes do when they stop: the adaptive unit writes its neurons,
    # the gait memory stores a learned gait under its slope.
    if driver.config.mode != "off" and au_p["neurons_out"]:
        driver.save(au_p["neurons_out"])
    store_learned_gait(walker, gm_p["slope_deg"], gm_p["learned_gaits_file"])
    video.close()
    if driver.sensor_unit is not None and driver.config.su_lateral_reflex:
        monitor.extra["lateral_reflex"] = driver.sensor_unit.lateral_summary()   # batch only (docs/climb.md)
    summary = monitor.summary()
    summary["slope_deg"] = setup.terrain.slope_deg
    trace = {k: np.asarray(v) for k, v in rec.items()} if record else {}
    return EpisodeResult(summary, monitor, driver, walker, trace, stop_reason)


def run_planned_episode(ep, **kw) -> EpisodeResult:
    """run_episode for one planned episode (sd2_bringup.scenarios.Episode): its parameters and stop steps.

    Ticks until its sim-time limit (`max_sim_time` over the 28 ms period, two spare: the first
    tick and the one that ends on the limit); `kw` as run_episode (observer, record, ...).
    """
    return run_episode(ep.params, max_ticks=int(ep.max_sim_time / 0.028) + 2, stop_steps=ep.stop_steps, **kw)


def run_scenario(episodes, progress=None, record: bool = False,
                 monitor: Optional[RunMonitor] = None, bag: Any = None) -> list[EpisodeResult]:
    """Run the episodes of a scenario (sd2_bringup.scenarios.episodes) in one process.

    As the launcher runs them as processes: /clock continues, neurons are
    carried by file, a fall ends the scenario. With `monitor`, every
    episode feeds that one RunMonitor (the launcher's summary). With `bag`,
    every episode writes into that one bag (the graph's one recorder).
    """
    results: list[EpisodeResult] = []
    t = 0.0
    for ep in episodes:
        ep.params["sim_node"]["time_offset"] = (t + 0.028) if results else 0.0
        r = run_planned_episode(ep, round_number=max(ep.round_number, 1), progress=progress, record=record,
                                monitor=monitor, bag=bag)
        results.append(r)
        t = r.monitor.sim_time
        if r.summary["fell"]:
            break
    return results
