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
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from fqcheck.freqresp.estimate import random_error
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.freqresp.spectra import spectra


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


def _conditioned_pair(G: np.ndarray, a: int, b: int, y: int) -> tuple[np.ndarray, np.ndarray]:
    """H of y to input b conditioned on input a, and its partial coherence."""
    gaa = G[a, a].real
    gbb_a = G[b, b].real - np.abs(G[a, b]) ** 2 / gaa
    gby_a = G[b, y] - G[b, a] * G[a, y] / gaa
    gyy_a = G[y, y].real - np.abs(G[a, y]) ** 2 / gaa
    with np.errstate(divide="ignore", invalid="ignore"):
        H = gby_a / gbb_a
        g2 = np.abs(gby_a) ** 2 / (gbb_a * gyy_a)
    return H, np.nan_to_num(np.clip(g2, 0.0, 1.0), nan=0.0)


def conditioned(
    u1: np.ndarray,
    u2: np.ndarray,
    y: np.ndarray,
    sample_rate_hz: float,
    omega: np.ndarray,
    window_s: float,
    overlap: float = 0.8,
    *,
    taper: str = "hann",
    detrend: str = "constant",
    segments: Sequence[tuple[int, int]] | None = None,
    band_average: bool = True,
    names: tuple[str, str, str] = ("u1", "u2", "y"),
) -> ConditionedResponses:
    """Conditioned responses y/u1 and y/u2 of a two-input record, one window ``window_s`` (s)."""
    sp = spectra(
        [u1, u2, y],
        sample_rate_hz,
        omega,
        window_s,
        overlap,
        taper=taper,
        detrend=detrend,
        segments=segments,
        band_average=band_average,
    )
    G = sp.G
    H1, g1 = _conditioned_pair(G, 1, 0, 2)
    H2, g2 = _conditioned_pair(G, 0, 1, 2)
    g11, g22, gyy = G[0, 0].real, G[1, 1].real, G[2, 2].real
    gbb = g22 - np.abs(G[0, 1]) ** 2 / g11
    gby = G[1, 2] - G[1, 0] * G[0, 2] / g11
    gyy_1 = gyy - np.abs(G[0, 2]) ** 2 / g11
    gyy_12 = gyy_1 - np.abs(gby) ** 2 / gbb
    multiple = np.clip(1.0 - gyy_12 / gyy, 0.0, 1.0)
    corr = np.clip(np.abs(G[0, 1]) ** 2 / (g11 * g22), 0.0, 1.0)
    n_eff = np.maximum(sp.n_d - 1.0, 1.0)
    method = {
        "estimator": "conditioned (two inputs)",
        "windows_s": [sp.window_s],
        "overlap": overlap,
        "taper": taper,
        "detrend": detrend,
        "band_average": band_average,
        "n_windows": [sp.n_windows],
        "n_d": sp.n_d.tolist(),
    }
    u1n, u2n, yn = names

    def fr(H: np.ndarray, g: np.ndarray, inp: str, other: str) -> FrequencyResponse:
        return FrequencyResponse(
            name=f"{yn}/{inp} | {other}",
            input=inp,
            output=yn,
            omega=sp.omega,
            H=H,
            coherence=g,
            random_error=random_error(g, n_eff),
            method={**method, "conditioned_on": other},
        )

    return ConditionedResponses(
        first=fr(H1, g1, u1n, u2n),
        second=fr(H2, g2, u2n, u1n),
        multiple_coherence=multiple,
        input_correlation=corr,
    )
