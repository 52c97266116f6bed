"""Files that are either complete or not there.

Every file the project writes (gaits, neuron values, summaries, parameter
files, bag metadata) goes through `atomic_write_text`. JSON has no NaN:
`nan_to_none` / `none_to_nan` are the one conversion. No ROS here.
"""
from __future__ import annotations

import json
import math
import os
import tempfile
from typing import Any, Optional, Sequence

import numpy as np


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Write to a temporary file beside `path`, fsync it, rename it over `path`.

    A reader (or a crash) never sees a half-written file.
    """
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def replace_section(path: str | os.PathLike, begin: str, end: str, text: str,
                    default: str = "# Benchmarks\n") -> None:
    """Replace the part of a file between two markers by `text`, or append it; atomically.

    `text` starts with `begin` and ends with `end`. The benchmark and
    documentation scripts each own one such section.
    """
    import re
    doc = open(path, encoding="utf-8").read() if os.path.exists(path) else default
    if begin in doc and end in doc:
        doc = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: text, doc, flags=re.S)
    else:
        doc = doc.rstrip("\n") + "\n\n" + text + "\n"
    atomic_write_text(path, doc)


def nan_to_none(x: Any) -> Any:
    """JSON has no NaN (or inf).

    None instead, in nested dicts, lists, tuples and numpy arrays; numpy
    scalars become Python numbers.
    """
    if isinstance(x, np.ndarray):
        x = x.tolist()
    elif isinstance(x, (np.floating, np.integer)):
        x = x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: nan_to_none(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [nan_to_none(v) for v in x]
    return x


def none_to_nan(values: Optional[Sequence[Optional[float]]]) -> Optional[np.ndarray]:
    """Invert nan_to_none for a vector read back from JSON/YAML: None -> NaN."""
    if values is None:
        return None
    return np.array([math.nan if x is None else float(x) for x in values], dtype=float)


def write_json(path: str | os.PathLike, data: Any, indent: int = 2) -> None:
    """Write `data` as JSON (NaN -> null), atomically."""
    atomic_write_text(path, json.dumps(nan_to_none(data), indent=indent, allow_nan=False) + "\n")
