"""LOES parameters: value, vary (free/fixed), min, max, and the optimizer's transform.

Defaults by kind (override per fit with ``bounds``; a form may override per name):

| kind        | default bounds        | optimizer variable         | starts sampled in            |
|-------------|-----------------------|----------------------------|------------------------------|
| gain K      | (-inf, inf)           | ln|K|, sign chosen per start | best K for each start (LS)  |
| delay tau   | [0, 1] s              | tau                        | best tau for each start (LS) |
| zeta        | [-1, 5]               | zeta                       | [0.05, 1.5]                  |
| frequency   | [1e-4, 1e4] rad/s     | ln omega                   | [lo/10, 3 hi] of fit range   |
| inv_time    | [1e-5, 1e4] rad/s     | ln(1/T)                    | [lo/10, 3 hi] of fit range   |

A parameter whose bounds are both positive is optimised in ln, both negative in
ln(-v), otherwise linearly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

DEFAULT_BOUNDS: dict[str, tuple[float, float]] = {
    "gain": (-np.inf, np.inf),
    "delay": (0.0, 1.0),
    "zeta": (-1.0, 5.0),
    "frequency": (1e-4, 1e4),
    "inv_time": (1e-5, 1e4),
}

UNITS = {"gain": "", "delay": "s", "zeta": "", "frequency": "rad/s", "inv_time": "rad/s"}


@dataclass
class Parameter:
    """One parameter of a fit (full name, e.g. ``nz.inv_T_nz1`` in a simultaneous fit)."""

    name: str
    kind: str
    value: float = np.nan
    vary: bool = True
    min: float = -np.inf
    max: float = np.inf
    initial: float | None = None  # user's initial value, if any
    gain_units: str = ""  # a gain's units (the response's gain units times s^(n - d))

    @property
    def mode(self) -> str:
        """'log', 'neglog', 'logabs' (free-sign gain) or 'lin'."""
        if self.min > 0:
            return "log"
        if self.max < 0:
            return "neglog"
        if self.kind == "gain" and np.isinf(self.min) and np.isinf(self.max):
            return "logabs"
        return "lin"

    @property
    def units(self) -> str:
        return self.gain_units if self.kind == "gain" else UNITS.get(self.kind, "")

    def to_x(self, v: float) -> float:
        m = self.mode
        if m in ("log", "logabs"):
            return float(np.log(abs(v)))
        if m == "neglog":
            return float(np.log(-v))
        return float(v)

    def from_x(self, x: np.ndarray | float, sign: float = 1.0) -> np.ndarray | float:
        m = self.mode
        if m == "log":
            return np.exp(x)
        if m == "logabs":
            return sign * np.exp(x)
        if m == "neglog":
            return -np.exp(x)
        return x

    def dv_dx(self, v: float) -> float:
        return float(v) if self.mode in ("log", "logabs", "neglog") else 1.0

    def x_bounds(self) -> tuple[float, float]:
        m = self.mode
        if m == "log":
            return float(np.log(self.min)), float(np.log(self.max)) if np.isfinite(
                self.max) else np.inf
        if m == "neglog":
            lo = float(np.log(-self.max))
            hi = float(np.log(-self.min)) if np.isfinite(self.min) else np.inf
            return lo, hi
        if m == "logabs":
            return -np.inf, np.inf
        return self.min, self.max

    def sample_box(self, fit_range: tuple[float, float]) -> tuple[float, float]:
        """Interval (in the optimizer variable) where multi-start points are drawn."""
        lo_w, hi_w = fit_range
        if self.kind in ("frequency", "inv_time"):
            a, b = lo_w / 10.0, 3.0 * hi_w
        elif self.kind == "zeta":
            a, b = 0.05, 1.5
        elif self.kind == "delay":
            a, b = 0.0, 0.3
        else:
            a, b = 1.0, 1.0
        a, b = max(a, self.min), min(b, self.max)
        if a > b:  # box outside the bounds: sample the bounded interval near its finite end
            a, b = (self.min, self.min + 1.0) if np.isfinite(self.min) else (self.max - 1.0,
                                                                               self.max)
            a, b = max(a, self.min), min(b, self.max)
        if self.mode == "log":
            return float(np.log(a)), float(np.log(b))
        if self.mode == "neglog":
            return float(np.log(-b)), float(np.log(-a))
        return float(a), float(b)
