"""run_stack.py refuses bad input before anything starts.

A clear one-line error naming what is wrong, exit code 2, no traceback, and no run
folder left behind that would block reusing --out (issue #12, cases 6, 8, 9).
"""
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("run_stack", ROOT / "scripts" / "run_stack.py")
run_stack = importlib.util.module_from_spec(spec)
spec.loader.exec_module(run_stack)


def refused(capsys, *args):
    try:
        rc = run_stack.main(list(args))
    except SystemExit as e:      # argparse
        rc = e.code
    err = capsys.readouterr().err
    assert rc == 2, err
    assert "Traceback" not in err
    return err


@pytest.mark.parametrize("steps", ["0", "-1", "1.5", "x"])
def test_steps_must_be_a_positive_integer(capsys, tmp_path, steps):
    err = refused(capsys, "level-walk", "--steps", steps, "--domain-id", "auto", "--out", str(tmp_path / "r"))
    assert "--steps" in err
    assert not (tmp_path / "r").exists()


def test_malformed_yaml_names_the_file_and_leaves_no_folder(capsys, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("pi_controller:\n  ros__parameters:\n    p: [1, 2\n")
    err = refused(capsys, "level-walk", "--params", str(bad), "--domain-id", "auto", "--out", str(tmp_path / "r"))
    assert str(bad) in err and "not valid YAML" in err and "line 4" in err
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("body, words", [
    ("pi_controller:\n  ros__parameters:\n    p_gain_typo: 1.0\n", ["pi_controller", "p_gain_typo"]),
    ("pi_controlr:\n  ros__parameters:\n    p: 1.0\n", ["pi_controlr", "unknown node section"]),
    ("adaptive_unit:\n  ros__parameters:\n    c1: 99.0\n", ["adaptive_unit", "c1", "outside"]),
    ("sim_node:\n  ros__parameters:\n    friction: one\n", ["friction", "number"]),
    ("gait_memory:\n  ros__parameters:\n    slope_deg: .inf\n", ["slope_deg", "finite"]),
    ("- a list\n", ["not a ROS 2 parameter file"]),
    ("pi_controller:\n  p: 1.0\n", ["no ros__parameters"]),
])
def test_bad_parameter_files_are_refused_with_the_name_and_node(capsys, tmp_path, body, words):
    f = tmp_path / "p.yaml"
    f.write_text(body)
    err = refused(capsys, "level-walk", "--params", str(f), "--domain-id", "auto", "--out", str(tmp_path / "r"))
    for w in words:
        assert w in err, (w, err)
    assert not (tmp_path / "r").exists()


def test_missing_params_file(capsys, tmp_path):
    err = refused(capsys, "level-walk", "--params", str(tmp_path / "none.yaml"), "--out", str(tmp_path / "r"))
    assert "none.yaml" in err and "No such file" in err


def test_unwritable_or_busy_out_is_refused(capsys, tmp_path):
    # --join: no look at the domain (no DDS in this tier); the refusal comes first anyway
    err = refused(capsys, "level-walk", "--steps", "1", "--domain-id", "0", "--join", "--out", "/proc/sd2-no-such-dir")
    assert "/proc/sd2-no-such-dir" in err
    full = tmp_path / "full"
    full.mkdir()
    (full / "x").write_text("")
    err = refused(capsys, "level-walk", "--domain-id", "0", "--join", "--out", str(full))
    assert "not empty" in err and str(full) in err
    afile = tmp_path / "afile"
    afile.write_text("")
    err = refused(capsys, "level-walk", "--domain-id", "0", "--join", "--out", str(afile))
    assert "not a folder" in err


@pytest.mark.parametrize("d", ["233", "-1", "seven"])
def test_bad_domain_ids(capsys, tmp_path, d):
    err = refused(capsys, "level-walk", "--domain-id", d, "--out", str(tmp_path / "r"))
    assert "--domain-id" in err


@pytest.mark.graph
def test_refusal_from_the_command_line_has_no_traceback(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("pi_controller:\n  ros__parameters:\n    p: [1, 2\n")
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "level-walk", "--params",
                        str(bad), "--out", str(tmp_path / "r")], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "Traceback" not in p.stderr and str(bad) in p.stderr


def test_start_up_handshake_waits_for_every_endpoint_to_match_every_other():
    from sd2_bringup.launcher import unmatched
    sim = {"pub": {"/joint_states": [2]}, "sub": {"/joint_commands": [1]}}
    pi = {"pub": {"/joint_commands": [1]}, "sub": {"/joint_states": [1]}}
    gait = {"pub": {}, "sub": {"/joint_states": [1]}}
    assert unmatched({"sim": sim, "pi": pi, "gait": gait}) == []
    rec = {"pub": {}, "sub": {"/joint_states": [0], "/joint_commands": [1]}}   # not matched by the sim yet
    assert unmatched({"sim": sim, "pi": pi, "gait": gait, "rec": rec}) == [
        "sim pub /joint_states 2/3", "pi pub /joint_commands 1/2", "rec sub /joint_states 0/1"]


@pytest.mark.parametrize("args,words", [
    (("static", "--course-blend", "2"), "needs a course"),
    (("climb", "--course-blend", "0"), "within (0, 10] m"),
    (("climb", "--course-blend", "12"), "within (0, 10] m")])
def test_course_blend_only_for_a_course_and_within_range(capsys, tmp_path, args, words):
    err = refused(capsys, *args, "--backend", "batch", "--out", str(tmp_path / "run"))
    assert words in err
    assert not (tmp_path / "run").exists()


def test_course_blend_reaches_the_simulator_only(tmp_path):
    from sd2_bringup.scenarios import episodes, scenario_args
    ep, = episodes(scenario_args("climb", slope=10.0, course_blend=4.0), tmp_path)
    sim = ep.params["sim_node"]
    assert (sim["terrain"], sim["slope_deg"], sim["course_blend"]) == ("course", 10.0, 4.0)
    assert "course_blend" not in ep.params.get("gait_memory", {}) and "slope_deg" not in ep.params["adaptive_unit"]
    plain, = episodes(scenario_args("climb", slope=10.0), tmp_path)
    assert plain.params["sim_node"]["course_blend"] == 0.0      # one edge: the parameter's default


def test_stall_watch_fires_only_after_the_limit_without_a_tick():
    from sd2_bringup.run_io import StallWatch
    w = StallWatch(5.0)
    assert w.stalled(1.0, 100.0) is None             # the first reading starts the clock
    assert w.stalled(1.0, 104.9) is None
    assert w.stalled(1.028, 104.95) is None          # a tick: the clock starts again
    assert w.stalled(1.028, 109.9) is None
    assert w.stalled(1.028, 110.5) == pytest.approx(5.55)
    assert StallWatch(0.0).stalled(1.0, 0.0) is None and StallWatch(0.0).stalled(1.0, 1e9) is None   # off
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="stall limit"):
            StallWatch(bad)


@pytest.mark.parametrize("bad", ["-1", "nan", "inf"])
def test_stall_timeout_must_be_finite_and_not_negative(capsys, tmp_path, bad):
    err = refused(capsys, "level-walk", "--stall-timeout", bad, "--domain-id", "auto", "--out", str(tmp_path / "r"))
    assert "--stall-timeout" in err
    assert not (tmp_path / "r").exists()


def test_params_repeated_layers_the_files_into_the_run_folders_parameters(tmp_path):
    """Two --params files through the batch backend: the run uses both, the later one winning."""
    import yaml
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    a.write_text("sim_node:\n  ros__parameters:\n    toe_outward: 0.0\n    heel_outward: 0.0\n")
    b.write_text("sim_node:\n  ros__parameters:\n    heel_outward: 0.004\n")
    out = tmp_path / "r"
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "level-walk", "--steps", "1",
                        "--backend", "batch", "--params", str(a), "--params", str(b), "--out", str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    used = yaml.safe_load(next(out.glob("params_*.yaml")).read_text())["sim_node"]["ros__parameters"]
    assert (used["toe_outward"], used["heel_outward"]) == (0.0, 0.004)
    missing = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "level-walk", "--backend",
                              "batch", "--params", str(a), "--params", str(tmp_path / "nope.yaml"),
                              "--out", str(tmp_path / "r2")], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert missing.returncode == 2 and "nope.yaml" in missing.stderr and "Traceback" not in missing.stderr
    assert not (tmp_path / "r2").exists()
