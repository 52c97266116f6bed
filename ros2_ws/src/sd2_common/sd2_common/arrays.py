"""The one check of a numeric array's shape and finiteness. No ROS here."""
from __future__ import annotations

import math
from typing import Any

import numpy as np

_SMALL = 64     # up to this many values the check runs on Python floats (a few us less than the ufuncs)


def checked_array(value: Any, shape: tuple[int, ...], name: str, allow_nan: bool = False) -> np.ndarray:
    """Return `value` as a float64 array (a copy) of `shape`, every value finite.

    With `allow_nan`, NaN ("not recorded") passes but infinity does not.
    Raises ValueError naming `name` otherwise.
    """
    arr = np.array(value, dtype=float)
    if arr.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {arr.shape}")
    # This runs several times per tick: small arrays are checked as Python floats (the same
    # IEEE classification), larger ones with ndarray methods (not np.any(...)).
    if arr.size <= _SMALL:
        values = arr.ravel().tolist()
        bad = any(map(math.isinf, values)) if allow_nan else not all(map(math.isfinite, values))
    else:
        bad = bool(np.isinf(arr).any()) if allow_nan else not np.isfinite(arr).all()
    if bad:
        raise ValueError(f"{name} must be finite{' (NaN allowed)' if allow_nan else ''}, got {arr.tolist()}")
    return arr
