"""Analytic models: a transfer function with a pure delay.

    H(s) = num(s) / den(s) * exp(-delay * s)

``num`` and ``den`` hold polynomial coefficients in descending powers of s
(the python-control / MATLAB convention).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TransferFunctionModel:
    num: tuple[float, ...]
    den: tuple[float, ...]
    delay_s: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "num", tuple(float(c) for c in self.num))
        object.__setattr__(self, "den", tuple(float(c) for c in self.den))
        if not self.den or all(c == 0.0 for c in self.den):
            raise ValueError("den must have a non-zero coefficient")

    def evaluate(self, omega: np.ndarray) -> np.ndarray:
        """Complex frequency response H(j omega), omega in rad/s."""
        s = 1j * np.asarray(omega, dtype=float)
        return np.polyval(self.num, s) / np.polyval(self.den, s) * np.exp(-self.delay_s * s)

    def simulate(self, time_s: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Response to the input ``u`` sampled on the uniform grid ``time_s``, from rest.

        The rational part is discretised exactly for a first-order hold of ``u``
        (scipy's ``lsim`` with linear interpolation); the delay shifts the input by
        ``delay_s`` with linear interpolation (zero before the record starts).
        """
        from scipy import signal

        num = np.trim_zeros(np.asarray(self.num), "f")
        den = np.trim_zeros(np.asarray(self.den), "f")
        if len(num) > len(den):
            raise ValueError("an improper transfer function cannot be simulated")
        t = np.asarray(time_s, dtype=float)
        u = np.asarray(u, dtype=float)
        if self.delay_s:
            u = np.interp(t - self.delay_s, t, u, left=0.0)
        sys = signal.lti(list(self.num), list(self.den))
        _, y, _ = signal.lsim(sys, u, t - t[0], interp=True)
        return np.asarray(y, dtype=float)
