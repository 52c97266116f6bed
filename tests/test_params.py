"""The parameter layer every node, the batch runner and the launcher share.

The packages' YAML files are valid and equal to the specs' defaults (so a node
started alone and the launcher see the same robot), bad values are rejected.
"""
import math
from pathlib import Path

import pytest

from sd2_bringup.stack_params import NODES, load_stack_params, merge, package_config, read_params_file
from sd2_control.config import GAIT_SPECS, PI_SPECS
from sd2_learning.config import AU_SPECS, au_from_params
from sd2_sim.config import SIM_SPECS, sim_setup
from sd2_common.params import resolve, round_seed

SPECS = {"sim_node": SIM_SPECS, "pi_controller": PI_SPECS, "gait_memory": GAIT_SPECS,
         "adaptive_unit": AU_SPECS}


@pytest.mark.parametrize("node", list(NODES))
def test_package_yaml_is_valid_and_equals_the_defaults(node):
    pkg, name = NODES[node]
    values = read_params_file(package_config(pkg, name))[node]
    resolved = resolve(SPECS[node], values, node)
    for k, v in values.items():
        default = SPECS[node][k][0]
        if isinstance(default, float) and math.isnan(default):
            assert math.isnan(v), k
        else:
            assert resolved[k] == default, f"{node}.{k}: YAML {v!r} != default {default!r}"


def test_unknown_parameter_is_an_error():
    with pytest.raises(ValueError, match="unknown parameter"):
        resolve(PI_SPECS, {"pgain": 3.0}, "pi_controller")


@pytest.mark.parametrize("node,name,value", [
    ("adaptive_unit", "pp", 8), ("adaptive_unit", "c1", -0.1), ("sim_node", "slope_deg", 25.0),
    ("pi_controller", "control_period", 0.0), ("sim_node", "gauge_noise_std", float("nan")),
    ("adaptive_unit", "train_every", 0), ("gait_memory", "hold_pp", -2)])
def test_out_of_range_or_non_finite_values_are_rejected(node, name, value):
    with pytest.raises(ValueError):
        resolve(SPECS[node], {name: value}, node)


def test_type_errors_are_rejected():
    with pytest.raises(ValueError, match="must be"):
        resolve(AU_SPECS, {"mode": 3}, "adaptive_unit")
    with pytest.raises(ValueError):
        au_from_params({"mode": "sometimes"})


def test_layers_merge_in_order(tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("sim_node:\n  ros__parameters:\n    slope_deg: 4.0\n"
                 "'**':\n  ros__parameters:\n    lockstep: false\n")
    p = load_stack_params(str(f), {"sim_node": {"seed": 9}})
    assert p["sim_node"]["slope_deg"] == 4.0 and p["sim_node"]["seed"] == 9
    assert all(p[n]["lockstep"] is False for n in NODES)
    s = sim_setup(p["sim_node"])
    assert s.terrain.kind == "slope" and s.terrain.slope_deg == 4.0
    assert s.params["seed"] == 9 and s.seed == round_seed(9, 1, "sim_node")   # round 1 of seed 9
    assert merge({"a": {"x": 1}}, {"a": {"x": 2}})["a"]["x"] == 2


def test_several_params_files_layer_in_order_later_files_win(tmp_path):
    """--params FILE --params FILE2: as several --params-file for one ROS 2 node (the narrow foot + the re-seek)."""
    from sd2_bringup.stack_params import load_stack_params
    root = Path(__file__).resolve().parents[1]
    narrow = root / "ros2_ws" / "src" / "sd2_sim" / "config" / "foot_narrow.yaml"
    reseek = tmp_path / "reseek.yaml"
    reseek.write_text("adaptive_unit:\n  ros__parameters:\n    su_landing_restop: true\n"
                      "sim_node:\n  ros__parameters:\n    heel_outward: 0.005\n")
    one = load_stack_params(str(narrow))
    both = load_stack_params([str(narrow), str(reseek)])
    assert one["adaptive_unit"]["su_landing_restop"] is False and one["sim_node"]["heel_outward"] == 0.0
    assert both["adaptive_unit"]["su_landing_restop"] is True and both["sim_node"]["heel_outward"] == 0.005
    assert both["sim_node"]["toe_outward"] == 0.0                      # the first file's, where the second is silent
    assert both["adaptive_unit"]["gait_file"] == one["adaptive_unit"]["gait_file"]
    assert load_stack_params([str(reseek), str(narrow)])["adaptive_unit"]["su_landing_restop"] is False
    assert load_stack_params([]) == load_stack_params(None)
    bad = tmp_path / "bad.yaml"
    bad.write_text("no_such_node:\n  ros__parameters:\n    x: 1\n")
    with pytest.raises(ValueError, match="bad.yaml"):
        load_stack_params([str(narrow), str(bad)])
