"""Parameters of the graph as plain dicts.

One place that says each node's parameter names, types and defaults, used
by the nodes (declare_parameter), the batch runner and the stack launcher
alike. No ROS here.

A parameter spec is (default, description, range or None). Ranges are
(lo, hi) and are checked here too, so a bad YAML fails the same way in the
batch runner as in a node.
"""
from __future__ import annotations

import math
from dataclasses import fields
from typing import Any, Mapping

import numpy as np

ParamSpec = tuple[Any, str, "tuple[float, float] | None"]


def dataclass_specs(cls, ranges: Mapping[str, tuple[float, float]] | None = None,
                    skip: tuple[str, ...] = ()) -> dict[str, ParamSpec]:
    """Parameter specs from a dataclass's fields and defaults (tuples become lists, i.e. ROS array parameters)."""
    ranges = ranges or {}
    out: dict[str, ParamSpec] = {}
    for f in fields(cls):
        if f.name in skip:
            continue
        v = f.default
        if isinstance(v, tuple):
            v = [float(x) for x in v]
        out[f.name] = (v, f"{cls.__name__}.{f.name}", ranges.get(f.name))
    return out


def _coerce(name: str, default: Any, value: Any) -> Any:
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ValueError(f"parameter {name} must be a bool, got {value!r}")
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():
                return int(value)
            raise ValueError(f"parameter {name} must be an integer, got {value!r}")
        return value
    if isinstance(default, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"parameter {name} must be a number, got {value!r}")
        return float(value)
    if isinstance(default, str):
        if not isinstance(value, str):
            raise ValueError(f"parameter {name} must be a string, got {value!r}")
        return value
    if isinstance(default, list):
        if not isinstance(value, (list, tuple)):
            raise ValueError(f"parameter {name} must be a list, got {value!r}")
        if default and isinstance(default[0], str):
            return [str(x) for x in value]
        return [float(x) for x in value]
    return value


def resolve(specs: Mapping[str, ParamSpec], values: Mapping[str, Any] | None,
            node: str = "") -> dict[str, Any]:
    """Defaults overlaid with `values`, type-checked and range-checked.

    Unknown names are an error (a typo in YAML must not pass silently).
    """
    values = dict(values or {})
    unknown = sorted(set(values) - set(specs) - {"use_sim_time"})
    if unknown:
        raise ValueError(f"{node or 'node'}: unknown parameter(s) {unknown}")
    out: dict[str, Any] = {}
    for name, (default, _desc, rng) in specs.items():
        v = _coerce(name, default, values[name]) if name in values else default
        nums = v if isinstance(v, list) else [v]
        nan_ok = isinstance(default, float) and math.isnan(default)   # NaN = "unknown"
        for x in nums:
            if isinstance(x, float) and not math.isfinite(x):
                if nan_ok and math.isnan(x):
                    continue
                raise ValueError(f"{node}: parameter {name} must be finite, got {v!r}")
            if rng is not None and isinstance(x, (int, float)) and not isinstance(x, bool):
                if not rng[0] <= x <= rng[1]:
                    raise ValueError(f"{node}: parameter {name}={x} outside [{rng[0]}, {rng[1]}]")
        out[name] = v
    return out


# Random streams derived from a run's seed, one per consumer (round_seed).
SEED_STREAMS = ("adaptive_unit", "sim_node")


def round_seed(seed: int, rnd: int, stream: str) -> int:
    """Return the seed `stream` uses in round `rnd` of a run with `seed`.

    SeedSequence([seed, rnd, index of stream in SEED_STREAMS]), first word,
    31 bits. Every round gets fresh sensor and selection noise, the two
    streams are independent, and round r of seed s is the same whether the
    rounds run in one process (batch runner) or in fresh processes (graph).
    """
    if stream not in SEED_STREAMS:
        raise ValueError(f"stream must be one of {SEED_STREAMS}, got {stream!r}")
    words = np.random.SeedSequence([int(seed), int(rnd), SEED_STREAMS.index(stream)]).generate_state(1)
    return int(words[0] & 0x7FFFFFFF)
