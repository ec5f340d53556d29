"""Sensors: delay, white noise, quantisation, range limit, then sampling."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .simulation import shift


@dataclass(frozen=True)
class Sensor:
    """Measurement: value(t - delay) + N(0, noise_sd^2), rounded to lsb, plus offset,
    limited to ``full_scale`` (a transducer or databus word range: +/- that value)."""

    noise_sd: float
    lsb: float = 0.0
    delay_s: float = 0.0
    offset: float = 0.0
    full_scale: float | None = None


def measure(y: np.ndarray, s: Sensor, rng: np.random.Generator, step: int) -> np.ndarray:
    """Sample the 1 kHz signal every ``step`` samples through the sensor."""
    v = shift(y, s.delay_s)[::step] + s.offset
    v = v + s.noise_sd * rng.standard_normal(len(v))
    if s.lsb:
        v = np.round(v / s.lsb) * s.lsb
    if s.full_scale is not None:
        v = np.clip(v, -s.full_scale, s.full_scale)
    return v


def sensor_truth(sensors: dict[str, Sensor]) -> dict[str, object]:
    return {n: {"noise_sd": s.noise_sd, "lsb": s.lsb, "delay_s": s.delay_s, "offset": s.offset}
            for n, s in sensors.items()}
