"""adaptive_unit parameters -> AdaptiveUnit + LearningDriver. No ROS here."""
from __future__ import annotations

import os
from typing import Any, Mapping

import numpy as np

from sd2_common.params import ParamSpec, dataclass_specs, resolve, round_seed
from sd2_control.config import load_gait

from .adaptive_unit import AdaptiveUnit, AUParams
from .driver import MODES, DriverConfig, LearningDriver
from .sensor_unit import SensorUnit

AU_SPECS: dict[str, ParamSpec] = {
    **dataclass_specs(AUParams, ranges={
        "c1": (0.0, 10.0), "c2": (0.0, 10.0), "dq_deg": (1e-5, 5.0), "eps_units": (0.0, 1e4),
        "force_unit_n": (1e-6, 100.0), "s1_threshold": (0.0, 1e6), "s2_threshold": (0.0, 1e6),
        "noise_amplitude": (0.0, 100.0)}, skip=("n_pp",)),
    **dataclass_specs(DriverConfig, ranges={
        "pp": (0, 7), "settle_setpoints": (0, 100000), "max_training_steps": (1, 10**7),
        "train_every": (1, 1000), "df_window": (1, 1000), "su_tolerance_xl": (1e-4, 10.0),
        "su_xl_window": (1, 10000), "su_converge_window": (1, 10000),
        "converge_window": (1, 10000), "su_max_training_steps": (1, 10**7),
        "su_recall_dq_deg": (1e-4, 10.0), "static_approach_tolerance_xl": (1e-4, 10.0),
        "su_landing_band_sigma": (0.0, 100.0), "su_landing_band_floor_n": (0.0, 1000.0),
        "su_roll_liftoff_gain": (1.0, 100.0), "su_roll_liftoff_from": (0.0, 0.99),
        "su_landing_restop_max_deg": (1e-3, 90.0)}),
    "seed": (0, "run seed; the selection noise of round r uses round_seed(seed, r)", (0, 2**31 - 1)),
    "round": (1, "training round number (neurons carried between rounds by file)", (1, 100000)),
    "neurons_in": ("", "JSON of neuron values to start from (empty: all zero, paper STEP 1); "
                   "a climb's also carries its learned gait (climb_learned, recalled with su_recall)", None),
    "neurons_out": ("", "JSON the neuron values are written to at the end of the round", None),
    "gait_file": ("", "gait YAML with df_bal per PP (empty: sd2_control's gait_level.yaml)", None),
    "lockstep": (True, "answer every foot-force stamp with a correction", None),
}


def _driver_config(values: Mapping[str, Any] | None) -> DriverConfig:
    """Return the DriverConfig of adaptive_unit parameters (defaults filled in, ranges checked)."""
    p = resolve(AU_SPECS, values, "adaptive_unit")
    return DriverConfig(**{k: p[k] for k in DriverConfig.__dataclass_fields__})


def reads_tilt(values: Mapping[str, Any] | None) -> bool:
    """Return DriverConfig.reads_tilt for adaptive_unit parameters."""
    return _driver_config(values).reads_tilt


def reads_effort(values: Mapping[str, Any] | None) -> bool:
    """Return DriverConfig.reads_effort for adaptive_unit parameters."""
    return _driver_config(values).reads_effort


def au_from_params(values: Mapping[str, Any] | None) -> tuple[dict, LearningDriver]:
    p = resolve(AU_SPECS, values, "adaptive_unit")
    if p["mode"] not in MODES:
        raise ValueError(f"adaptive_unit: mode must be one of {MODES}")
    au_params = AUParams(**{k: p[k] for k in AUParams.__dataclass_fields__ if k in p})
    au = AdaptiveUnit(au_params, seed=round_seed(p["seed"], p["round"], "adaptive_unit"))
    if p["neurons_in"]:
        if not os.path.exists(p["neurons_in"]):
            raise FileNotFoundError(f"adaptive_unit: neurons_in {p['neurons_in']} does not exist")
        au.load_neurons(p["neurons_in"])
    gait = load_gait(p["gait_file"])
    if gait.df_bal is None and p["mode"] != "off":
        raise ValueError("adaptive_unit: the gait file has no df_bal (record it on level ground)")
    trace = getattr(gait, "df_bal_trace", None)
    cfg = DriverConfig(**{k: p[k] for k in DriverConfig.__dataclass_fields__})
    df_bal = gait.df_bal if gait.df_bal is not None else np.zeros(8)
    driver = LearningDriver(au, cfg, df_bal, gait.swing_leg, trace)
    if cfg.mode == "climb":
        if gait.x_over_l_level is None:
            raise ValueError("adaptive_unit: climb needs the level gait's reference X/L per PP "
                             "(x_over_l_level in the gait file: scripts/record_level_reference.py)")
        band = None if gait.landing_df_level is None else (gait.landing_df_level, gait.landing_df_spread)
        su = SensorUnit(au, cfg, gait.x_over_l_level, df_bal, gait.swing_leg, pps=gait.pps, landing_band=band)
        if p["neurons_in"]:
            su.load_memory(AdaptiveUnit.read_state(p["neurons_in"]).get("climb_learned", []))
        driver.attach_sensor_unit(su)
    elif cfg.mode == "static" and cfg.static_approach and cfg.pp > 1:
        if gait.x_over_l_level is None:
            raise ValueError("adaptive_unit: static_approach needs the level gait's reference X/L per PP "
                             "(x_over_l_level in the gait file), or static_approach false")
        driver.attach_sensor_unit(SensorUnit(au, cfg, gait.x_over_l_level, df_bal, gait.swing_leg,
                                             pps=gait.pps, approach_until_pp=cfg.pp))
    return p, driver
