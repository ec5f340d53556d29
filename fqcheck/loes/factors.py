"""Factors of a low-order form: ``s``, a real root ``(s + a)`` and a quadratic.

Each factor F(s) is evaluated at s = j omega as its complex logarithm
ln F = ln|F| + j arg F with a phase that is continuous in omega (no unwrapping):

- ``Integrator``:  F = s,                         arg F = 90 deg
- ``RealRoot``:    F = s + a,                     arg F = atan2(omega, a) in (0, 180) deg
- ``Quadratic``:   F = s^2 + 2 zeta w s + w^2,    arg F = atan2(2 zeta w omega, w^2 - omega^2)

For zeta > 0 the quadratic's phase rises continuously from 0 to 180 deg, for
zeta < 0 it falls from 0 to -180 deg; ``atan2`` never wraps inside those ranges.
Gain in dB is (20 / ln 10) Re(ln F), phase in deg is (180 / pi) Im(ln F).

``dlog`` gives d(ln F)/dp = F'(p) / F for every parameter p of the factor, which
makes the Jacobian of gain and phase analytic.  Values broadcast: a parameter may
be a scalar or an (N, 1) array of N candidate values against M frequencies.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

ArrayLike = Any
Values = dict[str, Any]


@dataclass(frozen=True)
class Integrator:
    """F = s (a free integrator or differentiator), no parameter."""

    @property
    def params(self) -> tuple[str, ...]:
        return ()

    def log(self, omega: np.ndarray, values: Values) -> np.ndarray:
        return np.log(omega) + 0.5j * np.pi

    def dlog(self, omega: np.ndarray, values: Values) -> dict[str, np.ndarray]:
        return {}

    def roots(self, values: Values) -> list[complex]:
        return [0j]

    def describe(self) -> str:
        return "s"


@dataclass(frozen=True)
class RealRoot:
    """F = s + a, root at s = -a; ``a`` is an inverse time constant 1/T (rad/s)."""

    a: str

    @property
    def params(self) -> tuple[str, ...]:
        return (self.a,)

    def log(self, omega: np.ndarray, values: Values) -> np.ndarray:
        a = values[self.a]
        return 0.5 * np.log(omega**2 + a**2) + 1j * np.arctan2(omega, a)

    def dlog(self, omega: np.ndarray, values: Values) -> dict[str, np.ndarray]:
        a = values[self.a]
        return {self.a: 1.0 / (a + 1j * omega)}

    def roots(self, values: Values) -> list[complex]:
        return [complex(-values[self.a])]

    def describe(self) -> str:
        return f"(s + {self.a})"


@dataclass(frozen=True)
class Quadratic:
    """F = s^2 + 2 zeta w s + w^2 with parameters (zeta, w), w in rad/s."""

    zeta: str
    omega: str

    @property
    def params(self) -> tuple[str, ...]:
        return (self.zeta, self.omega)

    def _f(self, omega: np.ndarray, values: Values) -> np.ndarray:
        z, w = values[self.zeta], values[self.omega]
        return (w**2 - omega**2) + 2j * z * w * omega

    def log(self, omega: np.ndarray, values: Values) -> np.ndarray:
        z, w = values[self.zeta], values[self.omega]
        re = w**2 - omega**2
        im = 2.0 * z * w * omega
        return 0.5 * np.log(re**2 + im**2) + 1j * np.arctan2(im, re)

    def dlog(self, omega: np.ndarray, values: Values) -> dict[str, np.ndarray]:
        z, w = values[self.zeta], values[self.omega]
        f = self._f(omega, values)
        return {
            self.zeta: (2j * w * omega) / f,
            self.omega: (2.0 * w + 2j * z * omega) / f,
        }

    def roots(self, values: Values) -> list[complex]:
        z, w = float(values[self.zeta]), float(values[self.omega])
        return [complex(r) for r in np.roots([1.0, 2.0 * z * w, w * w])]

    def describe(self) -> str:
        return f"(s^2 + 2 {self.zeta} {self.omega} s + {self.omega}^2)"


Factor = Integrator | RealRoot | Quadratic
