"""The one writer of a run's results (launcher.write_results, issue #12 case 7).

A failed run leaves no neuron or learned-gait file that could pass for a good one, and
never writes --neurons-out.
"""
import json

import pytest

from sd2_bringup.launcher import write_results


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
