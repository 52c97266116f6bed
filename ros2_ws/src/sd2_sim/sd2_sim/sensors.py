"""Sensor models: potentiometers on the joints, strain gauges under the feet.

Each reading = truth + bias + gaussian noise, then quantised to the
resolution (resolution 0 = no quantisation). The caller owns the generator,
so one seed fixes every reading.
"""
from __future__ import annotations

import numpy as np


def _quantise(x: np.ndarray, resolution: float) -> np.ndarray:
    return x if resolution <= 0 else (x / resolution).round() * resolution


class Potentiometers:
    """Joint angle pots: an ADC of `resolution` rad per count plus noise."""

    def __init__(self, noise_std: float, resolution: float, n: int = 8) -> None:
        if noise_std < 0 or resolution < 0:
            raise ValueError("pot noise_std and resolution must be >= 0")
        self.noise_std, self.resolution, self.n = float(noise_std), float(resolution), n

    def measure(self, q: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        q = np.asarray(q, float)
        if q.shape != (self.n,):
            raise ValueError(f"expected {self.n} joint angles, got shape {q.shape}")
        noise = rng.normal(0.0, self.noise_std, self.n) if self.noise_std > 0 else 0.0
        return _quantise(q + noise, self.resolution)


class StrainGauges:
    """Toe/heel gauges [l_toe, l_heel, r_toe, r_heel], N normal to the sole."""

    def __init__(self, bias: tuple[float, ...], noise_std: float, resolution: float) -> None:
        if len(bias) != 4:
            raise ValueError(f"gauge bias needs 4 values, got {len(bias)}")
        if noise_std < 0 or resolution < 0:
            raise ValueError("gauge noise_std and resolution must be >= 0")
        self.bias = np.asarray(bias, float)
        self.noise_std, self.resolution = float(noise_std), float(resolution)

    def measure(self, forces: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        f = np.asarray(forces, float)
        if f.shape != (4,):
            raise ValueError(f"expected 4 gauge forces, got shape {f.shape}")
        noise = rng.normal(0.0, self.noise_std, 4) if self.noise_std > 0 else 0.0
        return _quantise(f + self.bias + noise, self.resolution)
