"""Shared test signals for the frequency-response stage (no dependency on examples/)."""

from __future__ import annotations

import numpy as np
from scipy import signal


def random_input(n: int, fs: float, corner_hz: float, seed: int) -> np.ndarray:
    """Band-limited Gaussian noise: white noise through a 4th-order Butterworth low-pass."""
    rng = np.random.default_rng(seed)
    b, a = signal.butter(4, corner_hz / (fs / 2.0))
    return np.asarray(signal.lfilter(b, a, rng.standard_normal(n)))


def sweep(duration_s: float, fs: float, omega_lo: float, omega_hi: float) -> np.ndarray:
    """Exponential sine sweep from omega_lo to omega_hi rad/s (Tischler-style, no jitter)."""
    t = np.arange(round(duration_s * fs)) / fs
    k = np.log(omega_hi / omega_lo) / duration_s
    phase = omega_lo * (np.exp(k * t) - 1.0) / k
    return np.asarray(np.sin(phase))
