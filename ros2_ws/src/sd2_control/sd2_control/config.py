"""pi_controller and gait_memory parameters -> cores. No ROS here."""
from __future__ import annotations

import math
import os
from typing import Any, Mapping

import numpy as np

from sd2_common.params import ParamSpec, resolve

from .gait import Gait, GaitLibrary, GaitWalker, WalkerConfig, load_yaml
from .pi_controller import ANTIWINDUP_STRATEGIES, InputWatchdog, PIController

PI_SPECS: dict[str, ParamSpec] = {
    # Tuned on the level gait with the N = 700 gearbox (docs/gait.md): stiff hips
    # hold the stance hip roll (largest load); softer ankles keep the 28 ms loop
    # from rocking the whole robot heel-toe on the stance foot. Keep equal to
    # config/pi_controller.yaml.
    "p": ([200.0, 200.0, 100.0, 100.0, 200.0, 200.0, 100.0, 100.0],
          "proportional gain, V/rad (1 value for all joints or 8)", (0.0, 1e4)),
    "i": ([1000.0, 1000.0, 300.0, 300.0, 1000.0, 1000.0, 300.0, 300.0],
          "integral gain, V/(rad s) (1 or 8 values)", (0.0, 1e5)),
    "u_min": (-12.0, "command clamp, V (the amplifier's -12 V)", (-1e3, 0.0)),
    "u_max": (12.0, "command clamp, V (the amplifier's +12 V)", (0.0, 1e3)),
    "antiwindup_strategy": ("back_calculation", f"one of {ANTIWINDUP_STRATEGIES}", None),
    "tracking_time_constant": (0.0, "s, back-calculation T_t (0: p/i)", (0.0, 100.0)),
    # In-position deadband (docs/servo.md): one potentiometer count (300 deg /
    # 4096 = 1.278 mrad) on every joint, once its setpoint has stayed within it
    # for 8 periods (224 ms). Holding a posture the loop then stops hunting
    # between counts and feeding their noise into the motors: df sigma at PP2
    # 4.6 N -> ~1.3 N; walking (setpoints moving) is the plain PI.
    "deadband": ([0.0012783] * 8, "rad, in-position dead zone on the error (1 or 8 values; 0: plain PI)", (0.0, 0.1)),
    "settle_periods": (8, "periods the setpoint must stay within deadband before the dead zone applies", (1, 1000)),
    "control_period": (0.028, "s, dt of the PI law (= the setpoint period)", (0.0005, 1.0)),
    "joint_state_timeout": (0.5, "s without joint states before commanding zero", (0.001, 60.0)),
    "lockstep": (True, "answer each joint state with the command for its stamp", None),
}

GAIT_SPECS: dict[str, ParamSpec] = {
    "gait_file": ("", "YAML of the designed level gait (empty: the package's config/gait_level.yaml)", None),
    "learned_gaits_file": ("", "YAML where learned gaits are stored and loaded from (empty: none)", None),
    "slope_deg": (math.nan, "slope if known, deg (NaN: unknown, walk the level gait)", (-20.0, 20.0)),
    "hold_pp": (-1, "-1 walk; 0..7 stop at that PP and hold it (static learning)", (-1, 7)),
    "hold_after_steps": (0, "complete steps before the PP is held", (0, 100000)),
    "hold_from_start": (False, "hold hold_pp from the first setpoint (start the robot in that posture)", None),
    "untrained_prior": (True, "climb: a PP not yet trained starts from the last trained PP's correction "
                        "(gait.prior_correction, docs/climb.md)", None),
    "parallel_swing_sole": (False, "climb's prior: a foot that swings takes the ankle-pitch change of the foot that "
                            "stays down, so its sole stays parallel to the stance sole (gait.prior_correction; off: "
                            "measured worse over 10 seeds, docs/climb.md)", None),
    "parallel_swing_min_deg": (0.0, "with parallel_swing_sole: only where the stance ankle's change is at least "
                               "this, deg (a foot turned by a slope, not a level landing's small turns)",
                               (0.0, 45.0)),
    "pd_store": ("pp", "pseudo-dynamic: 'pp' (paper: the phase's offset into PP k) or 'hold_blend' "
                 "(the hip pair's part into a correction held over the first half of phase k, blended into "
                 "the next over the second; gait.GaitWalker.advance)", None),
    "setpoint_period": (0.028, "s between setpoints", (0.0005, 1.0)),
    "wait_for_corrections": (False, "lockstep: wait for the adaptive unit's correction of each tick", None),
    "lockstep": (True, "emit the setpoint for each joint-state stamp", None),
    "stop_after_steps": (0, "emit no setpoint after the one that completes this many steps (0: walk on); "
                         "in lockstep the graph then stops on that tick, as the batch runner does", (0, 100000)),
}


def default_gait_file() -> str:
    here = os.path.dirname(os.path.abspath(__file__))
    for cand in (os.path.join(here, "..", "config", "gait_level.yaml"),):
        if os.path.exists(cand):
            return os.path.normpath(cand)
    try:
        from ament_index_python.packages import get_package_share_directory
        return os.path.join(get_package_share_directory("sd2_control"), "config", "gait_level.yaml")
    except Exception:  # noqa: BLE001 - no ament index: say what is missing below
        raise FileNotFoundError("no gait_level.yaml found (set gait_file)") from None


_LOADED: dict[tuple, Gait] = {}   # (path, mtime, size) -> the gait parsed from it


def load_gait(path: str = "") -> Gait:
    """Load a gait file as a new Gait.

    The parsed gait is kept per process (keyed by path, mtime and size) and
    each call returns a copy: a sweep's episodes load the same level gait
    many times, and its df_bal trace takes longer to parse than a walk's
    first hundred ticks take to run.
    """
    path = os.path.realpath(path or default_gait_file())
    st = os.stat(path)
    key = (path, st.st_mtime_ns, st.st_size)
    if key not in _LOADED:
        with open(path) as f:
            d = load_yaml(f)
        _LOADED[key] = Gait.from_dict(d.get("gait", d))
    return _LOADED[key].copy()


def pi_from_params(values: Mapping[str, Any] | None) -> tuple[dict, PIController, InputWatchdog]:
    p = resolve(PI_SPECS, values, "pi_controller")
    if p["antiwindup_strategy"] not in ANTIWINDUP_STRATEGIES:
        raise ValueError(f"pi_controller: antiwindup_strategy must be one of {ANTIWINDUP_STRATEGIES}")
    gains = {}
    for k in ("p", "i", "deadband"):
        v = np.asarray(p[k], float)
        if v.shape not in ((1,), (8,)):
            raise ValueError(f"pi_controller: {k} needs 1 or 8 values, got {len(v)}")
        gains[k] = v if v.shape == (8,) else float(v[0])
    tt = p["tracking_time_constant"] or None
    pi = PIController(8, p=gains["p"], i=gains["i"], u_min=p["u_min"], u_max=p["u_max"],
                      antiwindup_strategy=p["antiwindup_strategy"], tracking_time_constant=tt,
                      deadband=gains["deadband"], settle_periods=p["settle_periods"])
    return p, pi, InputWatchdog(timeout=p["joint_state_timeout"])


def gait_from_params(values: Mapping[str, Any] | None) -> tuple[dict, GaitWalker]:
    p = resolve(GAIT_SPECS, values, "gait_memory")
    library = GaitLibrary(load_gait(p["gait_file"]))
    lf = p["learned_gaits_file"]
    if lf and os.path.exists(lf):
        library.store_learned_from(GaitLibrary.load(lf))
    gait = None if math.isnan(p["slope_deg"]) else library.nearest(p["slope_deg"])
    config = WalkerConfig(p["hold_pp"], p["hold_after_steps"], p["hold_from_start"], p["untrained_prior"],
                          p["pd_store"], p["parallel_swing_sole"],
                          parallel_swing_min_deg=p["parallel_swing_min_deg"])
    return p, GaitWalker(library, config, gait)
