"""FrequencyResponse: the frozen result of the freqresp stage."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def _frozen(a: np.ndarray, dtype: type) -> np.ndarray:
    arr: np.ndarray = np.array(a, dtype=dtype)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class FrequencyResponse:
    """H(j omega) of ``output`` to ``input`` on the grid ``omega`` (rad/s, increasing).

    ``coherence`` is the ordinary coherence gamma^2 in [0, 1] (all ones for an
    analytic model). ``random_error`` is the normalised random error of |H|
    (a fraction, Bendat & Piersol eps_r), NaN where it is not known, zero for a model.
    """

    name: str
    input: str
    output: str
    omega: np.ndarray
    H: np.ndarray
    coherence: np.ndarray
    random_error: np.ndarray
    input_units: str = ""
    output_units: str = ""
    source: str = "measured"  # "measured" or "model"
    method: dict[str, object] = field(default_factory=dict)  # windows, overlap, taper ...

    def __post_init__(self) -> None:
        object.__setattr__(self, "omega", _frozen(self.omega, float))
        object.__setattr__(self, "H", _frozen(self.H, complex))
        object.__setattr__(self, "coherence", _frozen(self.coherence, float))
        object.__setattr__(self, "random_error", _frozen(self.random_error, float))
        n = len(self.omega)
        for name in ("H", "coherence", "random_error"):
            if len(getattr(self, name)) != n:
                raise ValueError(f"{name} has {len(getattr(self, name))} points, omega has {n}")
        if n > 1 and np.any(np.diff(self.omega) <= 0):
            raise ValueError("omega must be strictly increasing")

    @property
    def gain_db(self) -> np.ndarray:
        """20 log10 |H| in dB."""
        with np.errstate(divide="ignore"):
            return np.asarray(20.0 * np.log10(np.abs(self.H)))

    @property
    def phase_deg(self) -> np.ndarray:
        """Phase of H in degrees, unwrapped along omega (starting branch in (-180, 180])."""
        return np.asarray(np.degrees(np.unwrap(np.angle(self.H))))

    def _repr_html_(self) -> str:
        from fqcheck.freqresp.display import response_html

        return response_html(self)

    def coherent(self, threshold: float) -> np.ndarray:
        """Boolean mask of the points whose coherence is at least ``threshold``."""
        return np.asarray(self.coherence >= threshold)
