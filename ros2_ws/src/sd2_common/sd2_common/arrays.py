"""The one check of a numeric array's shape and finiteness. No ROS here."""
from __future__ import annotations

from typing import Any

import numpy as np


def checked_array(value: Any, shape: tuple[int, ...], name: str, allow_nan: bool = False) -> np.ndarray:
    """Return `value` as a float64 array (a copy) of `shape`, every value finite.

    With `allow_nan`, NaN ("not recorded") passes but infinity does not.
    Raises ValueError naming `name` otherwise.
    """
    arr = np.array(value, dtype=float)
    if arr.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {arr.shape}")
    # ndarray methods, not np.any(...): this runs several times per tick
    if np.isinf(arr).any() if allow_nan else not np.isfinite(arr).all():
        raise ValueError(f"{name} must be finite{' (NaN allowed)' if allow_nan else ''}, got {arr.tolist()}")
    return arr
