"""The graph's parameters.

The packages' YAML files, then a user's --params file, then the scenario's
overrides, in `node_name: ros__parameters:` form. The stack launcher hands
the merged file to every node; the batch runner reads the same dicts. No
ROS here.
"""
from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any, Mapping, Sequence

import yaml
from sd2_common.fileio import atomic_write_text

# node name -> (package, config file)
NODES = {
    "sim_node": ("sd2_sim", "sim_node.yaml"),
    "pi_controller": ("sd2_control", "pi_controller.yaml"),
    "gait_memory": ("sd2_control", "gait_memory.yaml"),
    "adaptive_unit": ("sd2_learning", "adaptive_unit.yaml"),
}


def package_config(package: str, name: str) -> Path:
    """Find a package's config file: the installed share/ copy, else the source tree."""
    try:
        from ament_index_python.packages import get_package_share_directory
        p = Path(get_package_share_directory(package)) / "config" / name
        if p.exists():
            return p
    except Exception:  # noqa: BLE001 - no ament index (plain checkout): use the source tree
        pass
    p = Path(__file__).resolve().parents[2] / package / "config" / name
    if not p.exists():
        raise FileNotFoundError(f"{package}/config/{name} not found")
    return p


def read_params_file(path: os.PathLike | str) -> dict[str, dict[str, Any]]:
    """Read {node: {param: value}} from a ROS 2 parameter file.

    A file that cannot be read or is not valid YAML is a ValueError naming the file.
    """
    try:
        with open(path) as f:
            data = yaml.safe_load(f) or {}
    except OSError as e:
        raise ValueError(f"{path}: cannot read the parameter file: {e.strerror}") from None
    except yaml.YAMLError as e:
        where = getattr(e, "problem_mark", None)
        at = f" (line {where.line + 1}, column {where.column + 1})" if where is not None else ""
        raise ValueError(f"{path}: not valid YAML{at}: {getattr(e, 'problem', None) or e}") from None
    if not isinstance(data, dict):
        raise ValueError(f"{path}: not a ROS 2 parameter file")
    out: dict[str, dict[str, Any]] = {}
    for node, body in data.items():
        node = str(node).lstrip("/")
        if not isinstance(body, dict) or "ros__parameters" not in body:
            raise ValueError(f"{path}: '{node}' has no ros__parameters")
        params = body["ros__parameters"] or {}
        if not isinstance(params, dict):
            raise ValueError(f"{path}: '{node}': ros__parameters must be a mapping")
        out[node] = dict(params)
    return out


def check_sections(params: Mapping[str, Any], source: str) -> None:
    """Check that every section is one of the graph's nodes (or '**').

    A section for a node that does not exist would be ignored silently.
    """
    unknown = sorted(n for n in params if n.lstrip("/") not in NODES and n.lstrip("/") != "**")
    if unknown:
        raise ValueError(f"{source}: unknown node section(s) {unknown}; the nodes are {sorted(NODES)}")


def merge(*layers: Mapping[str, Mapping[str, Any]]) -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {n: {} for n in NODES}
    for layer in layers:
        for node, params in layer.items():
            node = node.lstrip("/")
            if node == "**":
                for n in out:
                    out[n].update(copy.deepcopy(dict(params)))
            else:
                out.setdefault(node, {}).update(copy.deepcopy(dict(params)))
    return out


def params_files(user_files: str | os.PathLike | Sequence[str | os.PathLike] | None) -> list[str]:
    """Return the user's parameter files as a list: None, one path, or several (applied in this order)."""
    if not user_files:
        return []
    if isinstance(user_files, (str, os.PathLike)):
        return [os.fspath(user_files)]
    return [os.fspath(f) for f in user_files]


def load_stack_params(user_files: str | os.PathLike | Sequence[str | os.PathLike] | None = None,
                      overrides: Mapping[str, Mapping[str, Any]] | None = None) -> dict[str, dict[str, Any]]:
    """Every node's parameters: the packages' config files, then each user file in order, then `overrides`.

    Several files layer as several `--params-file` arguments do for one ROS 2 node: a later file's value
    replaces an earlier one's, key by key (for example a foot overlay, then a sensor-unit option).
    """
    base = {}
    for node, (pkg, name) in NODES.items():
        base.update(read_params_file(package_config(pkg, name)))
    users = []
    for f in params_files(user_files):
        user = read_params_file(f)
        check_sections(user, f)
        users.append(user)
    return merge(base, *users, overrides or {})


def write_params_file(params: Mapping[str, Mapping[str, Any]], path: os.PathLike | str) -> None:
    data = {node: {"ros__parameters": dict(p)} for node, p in params.items()}
    atomic_write_text(path, yaml.safe_dump(data, sort_keys=False))


def node_specs() -> dict[str, dict]:
    """Return each node's parameter specs (the tables its node declares from)."""
    from sd2_control.config import GAIT_SPECS, PI_SPECS
    from sd2_learning.config import AU_SPECS
    from sd2_sim.config import SIM_SPECS
    return {"sim_node": SIM_SPECS, "pi_controller": PI_SPECS, "gait_memory": GAIT_SPECS,
            "adaptive_unit": AU_SPECS}


def check_stack_params(params: Mapping[str, Mapping[str, Any]], source: str = "parameters") -> None:
    """Check the names, types and ranges of every node's parameters, before any node starts.

    An unknown name or node, or a bad value, is a ValueError that names the node and
    the parameter (the nodes check again on start).
    """
    from sd2_common.params import resolve
    check_sections(params, source)
    specs = node_specs()
    for node, values in params.items():
        node = node.lstrip("/")
        if node in specs:
            resolve(specs[node], values, node)
