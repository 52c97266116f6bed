"""scripts/sweep.py: a grid of batch runs whose table does not depend on how it ran.

Worker processes, one process, a local Ray instance; resumable, with the
rows the batch backend's summary.json files give.
"""
import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow     # whole static rounds in the batch runner

ROOT = Path(__file__).resolve().parents[1]


def sweep(*args, timeout=600):
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "sweep.py"), *args],
                       capture_output=True, text=True, timeout=timeout, cwd=ROOT)
    assert p.returncode == 0, p.stdout + p.stderr
    return p


def table(out: Path) -> list[dict]:
    rows = list(csv.DictReader(open(out / "results.csv")))
    for r in rows:
        assert float(r.pop("wall_time_s")) > 0
    return rows


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sweep")
    short = tmp / "short.yaml"
    short.write_text("adaptive_unit:\n  ros__parameters:\n    max_training_steps: 40\n")
    return tmp, ("static", "--slopes", "5,3", "--seeds", "2", "--pp", "2", "--params", str(short))


def test_jobs_and_ray_give_the_same_table(grid):
    tmp, args = grid
    sweep(*args, "--jobs", "2", "--out", str(tmp / "jobs2"))
    sweep(*args, "--ray", "--jobs", "2", "--out", str(tmp / "ray"))      # local Ray, num_cpus=2
    j, r = table(tmp / "jobs2"), table(tmp / "ray")
    assert j == r
    assert [(float(x["slope_deg"]), int(x["seed"])) for x in j] == [(3.0, 0), (3.0, 1), (5.0, 0), (5.0, 1)]
    for x in j:
        s = json.loads((tmp / "jobs2" / "runs" / x["cell"] / "summary.json").read_text())
        assert s["backend"] == "batch" and s["status"] == "ok" and s["seed"] == int(x["seed"])
        assert int(x["training_steps"]) == s["rounds"][0]["training_steps"] == 40
        assert x["converged"] == "False" and x["fell"] == "False"
    # different seeds, different runs (the seed reaches the cell)
    assert j[0]["cog_x_over_l_end"] != j[1]["cog_x_over_l_end"]
    assert (tmp / "jobs2" / "sweep.png").stat().st_size > 5000


def test_one_process_and_resume(grid):
    tmp, args = grid
    out = tmp / "jobs1"
    sweep(*args, "--jobs", "1", "--out", str(out))
    assert table(out) == table(tmp / "jobs2")
    done = out / "runs" / "slope+3_seed1" / "summary.json"
    before = done.stat().st_mtime_ns
    (out / "runs" / "slope+5_seed0" / "summary.json").unlink()       # as if interrupted
    p = sweep(*args, "--jobs", "2", "--out", str(out))
    assert "resuming: 3 of 4" in p.stderr
    assert done.stat().st_mtime_ns == before
    assert table(out) == table(tmp / "jobs2")
