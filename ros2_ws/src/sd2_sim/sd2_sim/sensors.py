"""Sensor models: potentiometers on the joints, strain gauges under the feet, an inclinometer on the torso.

Each reading = truth + bias + gaussian noise, then quantised to the
resolution (resolution 0 = no quantisation). The caller owns the generator,
so one seed fixes every reading.
"""
from __future__ import annotations

import math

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


class SensorPair:
    """The pots and the gauges read together: Potentiometers.measure then StrainGauges.measure, bit for bit.

    One noise draw of 8 + 4 values from the generator is the same stream as the two
    draws (numpy's normal(0, s) is 0.0 + s * standard_normal, value by value), and the
    sums, divisions and roundings are the same float64 operations, per value in Python
    floats instead of on two arrays (two dozen fewer numpy calls per tick). Where either sensor has no
    noise or no quantisation the two measure() calls run as they are.

    With `block` > 0 the fused path draws the noise of `block` readings at once and hands it
    out in order: the same values (a draw of k values is the values of k draws of one, in
    turn), one generator call per `block` ticks. Only for a generator this pair alone reads:
    it runs up to `block` readings ahead of the last one taken.
    """

    def __init__(self, pots: Potentiometers, gauges: StrainGauges, block: int = 0) -> None:
        self.pots, self.gauges = pots, gauges
        if block < 0:
            raise ValueError(f"block must be >= 0, got {block}")
        self.block = int(block)
        self._buf_rng, self._buf, self._at = None, [], 0   # the pre-drawn noise of generator _buf_rng
        n = pots.n
        self.fused = min(pots.noise_std, gauges.noise_std, pots.resolution, gauges.resolution) > 0
        self._n = n
        self._std_l = [pots.noise_std] * n + [gauges.noise_std] * 4      # per value, Python floats
        self._res_l = [pots.resolution] * n + [gauges.resolution] * 4
        self._bias = gauges.bias.tolist()

    def measure(self, q: np.ndarray, forces: list, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """Return (pot readings, gauge readings) of true joint angles q (n,) and gauge loads `forces` (4 floats)."""
        if not self.fused:
            return self.pots.measure(q, rng), self.gauges.measure(np.array(forces, float), rng)
        q = np.asarray(q, float)
        if q.shape != (self._n,) or len(forces) != 4:
            raise ValueError(f"expected {self._n} joint angles and 4 gauge forces, got {q.shape} and {len(forces)}")
        # Per value in Python floats, the same float64 operations in the same order as the
        # arrays' (noise = 0.0 + std * z, truth + noise, / resolution, rint, * resolution; x * y
        # and 0.0 + y as y * x and y + 0.0: IEEE addition and multiplication commute, signed
        # zeros too): a dozen numpy calls on 12 values were 4 % of a batch tick.
        k = self._n + 4
        if not self.block:
            z = rng.standard_normal(k).tolist()
        else:
            if rng is not self._buf_rng or self._at + k > len(self._buf):
                if rng is not self._buf_rng:
                    self._buf_rng, self._buf, self._at = rng, [], 0
                self._buf = self._buf[self._at:] + rng.standard_normal(k * self.block).tolist()
                self._at = 0
            z = self._buf[self._at:self._at + k]
            self._at += k
        truth = q.tolist()
        truth += [f + b for f, b in zip(forces, self._bias)]   # f + bias per gauge, as the array's
        out = []
        for x, zk, sd, r in zip(truth, z, self._std_l, self._res_l):
            v = (x + (zk * sd + 0.0)) / r
            try:
                k = float(round(v))       # round half to even, as np.rint
            except (OverflowError, ValueError):
                k = v                     # inf or nan: np.rint passes it through
            if k == 0.0:
                k = math.copysign(0.0, v)     # np.rint keeps the sign of a zero result
            out.append(k * r)
        n = self._n
        return np.array(out[:n]), np.array(out[n:])


def _quantise_each(x: np.ndarray, resolution: np.ndarray) -> np.ndarray:
    """_quantise with a resolution per value (all > 0)."""
    return (x / resolution).round() * resolution


def tilt_of(rot) -> tuple[float, float]:
    """Return (roll, pitch) rad of a body to gravity from its world rotation matrix (row-major 3x3 or 9 values).

    roll about the body's x axis (positive: its y axis tips down, the COG goes
    to -y), pitch about y; the torso's in /ground_truth and the inclinometer's.
    """
    r = rot if len(rot) == 9 else np.asarray(rot, dtype=float).reshape(9)
    # in Python floats: np.clip's and np.asarray's wrappers were 8 of its 9 us, every tick of every
    # episode (the same values: the comparisons keep -0.0 and NaN as np.clip does)
    s = -float(r[6])
    s = -1.0 if s < -1.0 else (1.0 if s > 1.0 else s)
    return math.atan2(float(r[7]), float(r[8])), math.asin(s)


class Inclinometer:
    """Torso roll and pitch to gravity [roll, pitch], rad: truth + gaussian noise (no bias, no quantisation)."""

    def __init__(self, noise_std: float) -> None:
        if not noise_std >= 0:
            raise ValueError(f"inclinometer noise_std must be >= 0, got {noise_std}")
        self.noise_std = float(noise_std)

    def measure(self, rot, rng: np.random.Generator) -> np.ndarray:
        roll, pitch = tilt_of(rot)
        if self.noise_std > 0:
            z = rng.standard_normal(2)      # one draw of two, as before: the same stream
            roll, pitch = roll + self.noise_std * float(z[0]), pitch + self.noise_std * float(z[1])
        return np.array([roll, pitch])


def substream(seed, key: int) -> np.random.Generator:
    """Return a generator of its own for one sensor, from the run's seed (key: which sensor)."""
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(key,))))
