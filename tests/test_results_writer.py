"""The one writer of a run's results (run_io.write_results, issue #12 case 7), and a batch run without rclpy.

A failed run leaves no neuron or learned-gait file that could pass for a good one, and
never writes --neurons-out.
"""
import json
import subprocess
import sys
from pathlib import Path

import pytest

from sd2_bringup.run_io import write_results

ROOT = Path(__file__).resolve().parents[1]
# rclpy made unimportable, as on a machine with the cores but no ROS 2 client library.
NO_RCLPY = "import sys; sys.modules['rclpy'] = None\n"


def run_folder(tmp_path):
    out = tmp_path / "run"
    out.mkdir()
    (out / "neurons_round1.json").write_text('{"format": "x", "round": 1}')
    (out / "learned_gaits_round1.yaml").write_text("gaits: {}\n")
    return out


@pytest.mark.parametrize("summary", [
    {"status": "error", "error": "nodes exited badly: {'pi_controller': -9}", "fell": False},
    {"status": "interrupted", "error": "interrupted by the user (SIGINT)", "fell": False},
    {"status": "terminated", "error": "terminated by SIGTERM", "fell": False},
    {"status": "ok", "error": "", "fell": True},
])
def test_a_failed_run_writes_no_results_that_look_good(tmp_path, summary):
    out = run_folder(tmp_path)
    nout = tmp_path / "n.json"
    done = write_results(out, summary, str(nout))
    assert not nout.exists() and done["neurons_out"] is None
    assert sorted(p.name for p in out.iterdir()) == [
        "learned_gaits_round1.yaml.failed", "neurons_round1.json.failed", "summary.json"]
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == summary["status"]
    assert sorted(s["results"]["marked_failed"]) == ["learned_gaits_round1.yaml.failed", "neurons_round1.json.failed"]


def test_a_good_run_copies_the_last_neurons(tmp_path):
    out = run_folder(tmp_path)
    nout = tmp_path / "n.json"
    done = write_results(out, {"status": "ok", "error": "", "fell": False, "x": float("nan")}, str(nout))
    assert nout.read_text() == '{"format": "x", "round": 1}' and done["neurons_out"] == str(nout)
    s = json.loads((out / "summary.json").read_text())
    assert s["x"] is None and s["results"]["marked_failed"] == []
    assert (out / "neurons_round1.json").exists()


def test_the_batch_backend_modules_import_without_rclpy():
    code = NO_RCLPY + ("import runpy\n"
                       "import sd2_bringup.backends, sd2_bringup.batch, sd2_bringup.run_io, sd2_bringup.sweep\n"
                       f"runpy.run_path({str(ROOT / 'scripts' / 'run_stack.py')!r}, run_name='not_main')\n"
                       "assert 'sd2_bringup.launcher' not in sys.modules\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr


@pytest.mark.slow
def test_a_batch_run_never_imports_rclpy(tmp_path):
    out = tmp_path / "run"
    code = NO_RCLPY + ("import runpy\n"
                       f"sys.argv = ['run_stack.py', 'level-walk', '--steps', '1', '--backend', 'batch', "
                       f"'--out', {str(out)!r}]\n"
                       f"runpy.run_path({str(ROOT / 'scripts' / 'run_stack.py')!r}, run_name='__main__')\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "ok" and s["backend"] == "batch" and s["steps_completed"] == 1
