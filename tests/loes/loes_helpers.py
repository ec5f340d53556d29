"""Helpers for the LOES tests: analytic model responses on a grid holding the cost points."""

from __future__ import annotations

import numpy as np

from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.forms import get_form


def grid(lo: float, hi: float, per_interval: int = 10, n_points: int = 20) -> np.ndarray:
    """Log grid over [lo, hi] that contains the n_points cost frequencies exactly, so the
    interpolation of noise-free data to the cost points is exact."""
    return np.logspace(np.log10(lo), np.log10(hi), (n_points - 1) * per_interval + 1)


def model_response(form: str, values: dict[str, float], lo: float, hi: float,
                   name: str = "") -> FrequencyResponse:
    w = grid(lo, hi)
    H = get_form(form).response(w, values)
    n = len(w)
    return FrequencyResponse(name or form, "u", "y", w, H, np.ones(n), np.zeros(n),
                             source="model")
