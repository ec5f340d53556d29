"""Two-input conditioning (CIFER's MISOSA idea): y = G1 u1 + G2 u2 + n with correlated inputs.

With the spectra G_ij = E[conj(U_i) U_j] (``spectra``), the part of u2 and of y that is
linearly related to u1 is removed (conditioned spectra, Bendat & Piersol, *Random
Data*, 4th ed., Ch. 7)::

    G_22.1 = G_22 - |G_12|^2 / G_11
    G_2y.1 = G_2y - G_21 G_1y / G_11           (G_21 = conj(G_12))
    G_yy.1 = G_yy - |G_1y|^2 / G_11
    G2     = G_2y.1 / G_22.1                    (and symmetrically for G1)
    partial coherence gamma^2_2y.1 = |G_2y.1|^2 / (G_22.1 G_yy.1)
    multiple coherence gamma^2_y:x = 1 - G_yy.12 / G_yy,  G_yy.12 = G_yy.1 - |G_2y.1|^2 / G_22.1

Random error of each conditioned response: the single-input formula with the partial
coherence and n_d reduced by the one conditioning input,
eps_i = sqrt(1 - gamma^2_iy.j) / (|gamma_iy.j| sqrt(2 (n_d - 1))) (Bendat & Piersol, Ch. 9,
random errors of conditioned estimates).

Several windows (CIFER's MISOSA per window, then COMPOSITE; Tischler & Remple, *Aircraft
and Rotorcraft System Identification*, 2nd ed., Ch. 8-9): for each window T_i the
conditioned 2x2 spectra [[G_ii.j, G_iy.j], [G_yi.j, G_yy.j]] with n_d,i - 1 averages are
combined by :func:`fqcheck.freqresp.composite.combine`, the same rule and weights as the
single-input composite (bias-aware 1 / (var + b^2) by default, with the partial coherence
in place of the ordinary one), so H^c = G_iy.j^c / G_ii.j^c, the partial coherence
|G_iy.j^c|^2 / (G_ii.j^c G_yy.j^c), n_c = sum w_k (n_d,k - 1) and eps_c from them as above.
The multiple coherence and the input correlation come from the full 3x3 spectra averaged
with the weights of ``first``. One window gives exactly the single-window estimate.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from fqcheck.freqresp.composite import combine, record_windows, window_spectra
from fqcheck.freqresp.conditioning import conditioned_spectra
from fqcheck.freqresp.estimate import random_error
from fqcheck.freqresp.response import FrequencyResponse


@dataclass(frozen=True)
class ConditionedResponses:
    """G1 = y/u1 conditioned on u2 (``first``), G2 = y/u2 conditioned on u1 (``second``).

    Each response's ``coherence`` is its partial coherence; ``multiple_coherence`` is
    gamma^2_y:x, the fraction of the output spectrum explained by both inputs together;
    ``input_correlation`` is the ordinary coherence between the two inputs.
    """

    first: FrequencyResponse
    second: FrequencyResponse
    multiple_coherence: np.ndarray
    input_correlation: np.ndarray


def _coherence(C: np.ndarray) -> np.ndarray:
    with np.errstate(divide="ignore", invalid="ignore"):
        g2 = np.abs(C[0, 1]) ** 2 / (C[0, 0].real * C[1, 1].real)
    return np.asarray(np.nan_to_num(np.clip(g2, 0.0, 1.0), nan=0.0))


def conditioned(
    u1: np.ndarray,
    u2: np.ndarray,
    y: np.ndarray,
    sample_rate_hz: float,
    omega: np.ndarray,
    windows_s: float | Sequence[float] | None = None,
    overlap: float = 0.8,
    *,
    taper: str = "hann",
    detrend: str = "constant",
    segments: Sequence[tuple[int, int]] | None = None,
    min_periods: float = 1.0,
    weighting: str = "bias",
    band_average: bool = True,
    names: tuple[str, str, str] = ("u1", "u2", "y"),
) -> ConditionedResponses:
    """Conditioned responses y/u1 and y/u2 of a two-input record, composite over ``windows_s`` (s).

    ``windows_s``: one length (a single-window estimate), several (the composite of the
    module docstring) or None (:func:`fqcheck.freqresp.composite.default_windows`, as for
    :func:`fqcheck.freqresp.composite.composite`; windows longer than the longest segment
    are dropped). ``min_periods`` and ``weighting`` as for the composite, but the default
    stays ``"bias"``: on the two-input test system (tests/freqresp/test_miso_composite.py)
    the single-input default ``"correlated"`` was worse on the conditioned responses
    (noise-free G2 0.32 dB against 0.25 dB at the lowest frequency; with noise, 0.199
    against 0.191 RMS on the damped mode), its error model being that of one input.
    """
    omega = np.asarray(omega, dtype=float)
    if windows_s is not None and np.ndim(windows_s) == 0:
        windows_s = [float(windows_s)]  # type: ignore[arg-type]
    segs, wins = record_windows(
        len(np.asarray(u1).ravel()), sample_rate_hz, omega,
        windows_s,  # type: ignore[arg-type]
        segments,
    )
    per = window_spectra([u1, u2, y], sample_rate_hz, omega, wins, overlap, taper=taper,
                         detrend=detrend, segments=segs, band_average=band_average)
    pairs = {}
    for key, a, b in (("first", 1, 0), ("second", 0, 1)):
        cond = [
            replace(sp, G=conditioned_spectra(sp.G, a, b, 2), n_d=np.maximum(sp.n_d - 1.0, 1.0))
            for sp in per
        ]
        pairs[key] = combine(cond, 0, 1, min_periods, weighting)
    weights = pairs["first"][2]
    G = np.asarray(sum(weights[i][None, None, :] * sp.G for i, sp in enumerate(per)))
    g11, g22, gyy = G[0, 0].real, G[1, 1].real, G[2, 2].real
    C = conditioned_spectra(G, 0, 1, 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        gyy_12 = C[1, 1].real - np.abs(C[0, 1]) ** 2 / C[0, 0].real
        multiple = np.nan_to_num(np.clip(1.0 - gyy_12 / gyy, 0.0, 1.0), nan=0.0)
        corr = np.nan_to_num(np.clip(np.abs(G[0, 1]) ** 2 / (g11 * g22), 0.0, 1.0), nan=0.0)
    t_longest = max(wins)
    method = {
        "estimator": "conditioned composite (two inputs)" if len(per) > 1
        else "conditioned (two inputs)",
        "windows_s": [sp.window_s for sp in per],
        "overlap": overlap,
        "taper": taper,
        "detrend": detrend,
        "band_average": band_average,
        "min_periods": min_periods,
        "weighting": weighting,
        "n_windows": [sp.n_windows for sp in per],
        "omega_supported_min": 2.0 * np.pi * min_periods / t_longest,
    }
    u1n, u2n, yn = names

    def fr(key: str, inp: str, other: str) -> FrequencyResponse:
        Gc, n_c, w, _valid, H = pairs[key]
        g2 = _coherence(Gc)
        return FrequencyResponse(
            name=f"{yn}/{inp} | {other}",
            input=inp,
            output=yn,
            omega=omega,
            H=H,
            coherence=g2,
            random_error=random_error(g2, n_c),
            method={**method, "n_d": n_c.tolist(), "weights": w.tolist(),
                    "conditioned_on": other},
        )

    return ConditionedResponses(
        first=fr("first", u1n, u2n),
        second=fr("second", u2n, u1n),
        multiple_coherence=multiple,
        input_correlation=corr,
    )
