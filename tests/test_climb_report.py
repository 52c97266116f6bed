"""scripts/climb_report.py: the robustness table's climbed fraction and its interval."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _report():
    spec = importlib.util.spec_from_file_location("climb_report", ROOT / "scripts" / "climb_report.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_wilson_interval_known_values():
    w = _report().wilson
    lo, hi = w(6, 10)
    assert lo == pytest.approx(0.3127, abs=1e-4) and hi == pytest.approx(0.8318, abs=1e-4)
    assert w(0, 10) == (0.0, pytest.approx(0.2775, abs=1e-4))      # not empty at 0/n
    assert w(10, 10) == (pytest.approx(0.7225, abs=1e-4), 1.0)
    lo2, hi2 = w(2, 10)
    assert hi2 > 0.5 > lo2 and lo2 < 0.3127 < hi2     # 2/10 and 6/10: overlapping intervals
    with pytest.raises(ValueError):
        w(3, 2)


def test_table_row_counts_falls_and_interval():
    rep = _report()
    ok = {"slope_deg": 5.0, "status": "ok", "fell": False, "steps_completed": 8, "rounds": [],
          "support_margin_ratio_by_pp": [1.0] * 8, "wall_time_s": 10.0,
          "reference_x_over_l_by_pp": [1.0] * 8, "cog_x_over_l_by_step": [[1.05] * 8]}
    fell = {"slope_deg": 5.0, "status": "ok", "fell": True, "steps_completed": 3,
            "rounds": [{"pp": 3, "training_steps": 100}], "wall_time_s": 6.0}
    quiet = dict(ok, steps_without_training_at_end=2)
    lines = rep.table([ok, fell, quiet], steps=8).splitlines()
    assert lines[2].startswith("| +5 | 2/3 (0.21-0.94) | 1 (3) | 33 (100) | 3 |")
    assert "| 1.00 | 0.050 | 1 |" in lines[2]       # ok trained in its last step: it misses the targets
    assert lines[-1] == "| all | 2/3 | 1 | | | | | 1 | |"


def test_meets_targets_reads_every_pp():
    rep = _report()
    good = {"status": "ok", "fell": False, "steps_completed": 8, "steps_without_training_at_end": 3,
            "support_margin_ratio_by_pp": [0.9] * 8, "reference_x_over_l_by_pp": [1.0] * 8,
            "cog_x_over_l_by_step": [[1.1] * 8]}
    assert rep.meets_targets(good, 8)
    assert not rep.meets_targets(dict(good, steps_completed=7), 8)
    assert not rep.meets_targets(dict(good, support_margin_ratio_by_pp=[0.9] * 7 + [0.79]), 8)
    assert not rep.meets_targets(dict(good, support_margin_ratio_by_pp=[0.9] * 7 + [None]), 8)
    assert not rep.meets_targets(dict(good, cog_x_over_l_by_step=[[1.1] * 7 + [1.16]]), 8)
    assert not rep.meets_targets(dict(good, cog_x_over_l_by_step=[[1.1] * 7 + [None]]), 8)   # a PP not read
    assert not rep.meets_targets(dict(good, steps_without_training_at_end=1), 8)
    assert not rep.meets_targets(dict(good, fell=True), 8)


def test_yaw_table_splits_the_climbs_at_the_heading_limit():
    rep = _report()

    def run(yaw, fell):
        return {"slope_deg": 7.0, "status": "ok", "fell": fell, "steps_completed": 4 if fell else 8,
                "max_abs_torso_yaw_deg": yaw}
    rows = [run(7.2, True), run(8.8, True), run(2.6, False), run(1.0, False), run(3.0, True),
            {"slope_deg": 7.0, "status": "ok", "fell": False, "steps_completed": 8}]   # no heading: not counted
    big, small = rep.yaw_table(rows, steps=8, limit_deg=4.0).splitlines()[2:]
    assert big == "| more than 4 deg | 2 | 0 | 2 | 8.0, - |"
    assert small == "| 4 deg or less | 3 | 2 | 1 | 3.0, 1.8 |"
