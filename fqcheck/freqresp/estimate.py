"""Single-window frequency-response estimate: H1, coherence, random error.

    H1(omega)      = G_uy / G_uu
    gamma^2(omega) = |G_uy|^2 / (G_uu G_yy)
    eps_r(omega)   = sqrt(1 - gamma^2) / (|gamma| sqrt(2 n_d))   (normalised random error of |H|)
    sigma_phi      = eps_r rad (arcsin(eps_r) when large)         (random error of the phase)

Bendat & Piersol, *Random Data*, 4th ed. (2010), Sec. 9.2 (random errors of
frequency-response gain and phase estimates); the same formulas are used by CIFER
(Tischler & Remple, *Aircraft and Rotorcraft System Identification*, 2nd ed., Ch. 7).
``n_d`` is the effective number of independent averages: the overlapped windows
are counted with Welch's (1967) overlap correlation of the taper and the
band-averaged frequencies with the taper's adjacent-frequency correlation
(:func:`fqcheck.freqresp.spectra.effective_windows`, ``band_correlation_factor``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from fqcheck.freqresp.conditioning import slope_corrected
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.freqresp.spectra import Spectra, spectra

_GAMMA2_MAX = 1.0 - 1e-15


def random_error(coherence: np.ndarray, n_d: np.ndarray | float) -> np.ndarray:
    """eps_r = sqrt(1 - gamma^2) / (|gamma| sqrt(2 n_d)) (Bendat & Piersol, Sec. 9.2).

    Zero where the coherence is 1, infinite where it is 0.
    """
    g2 = np.clip(np.asarray(coherence, dtype=float), 0.0, 1.0)
    n = np.asarray(n_d, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        eps = np.sqrt(np.clip(1.0 - g2, 0.0, None)) / (np.sqrt(g2) * np.sqrt(2.0 * n))
    return np.asarray(np.where(g2 <= 0.0, np.inf, eps))


def phase_error_deg(fr: FrequencyResponse) -> np.ndarray:
    """Random error of the phase in degrees: sigma_phi = arcsin(min(eps_r, 1)) ~ eps_r rad.

    Bendat & Piersol, Sec. 9.2 (the small-error form sigma_phi ~ eps_r; arcsin keeps it
    at most 90 deg where the gain error reaches 100 %).
    """
    return np.asarray(np.degrees(np.arcsin(np.minimum(fr.random_error, 1.0))))


def response_from_spectra(
    sp: Spectra, i_in: int = 0, i_out: int = 1
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(H1, gamma^2, eps_r) of channel ``i_out`` to channel ``i_in`` of ``sp``."""
    guu = sp.G[i_in, i_in].real
    gyy = sp.G[i_out, i_out].real
    guy = sp.G[i_in, i_out]
    with np.errstate(divide="ignore", invalid="ignore"):
        H = guy / guu
        g2 = np.abs(guy) ** 2 / (guu * gyy)
    g2 = np.nan_to_num(np.clip(g2, 0.0, 1.0), nan=0.0)
    return H, g2, random_error(g2, sp.n_d)


def estimate(
    u: np.ndarray,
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
    slope_correction: bool = False,
    name: str = "",
    input: str = "u",
    output: str = "y",
) -> FrequencyResponse:
    """H1 estimate of ``y`` to ``u`` with one window length ``window_s`` (s) on ``omega`` (rad/s).

    See the module docstring for the formulas; ``random_error`` is eps_r and
    ``method["n_d"]`` the effective number of averages at every frequency.
    ``slope_correction=True``: the output conditioned on the slope-tapered input, as
    every window of the composite (:mod:`fqcheck.freqresp.composite`, step 1); the plain
    H1 by default.
    """
    sp = spectra(
        [u, y],
        sample_rate_hz,
        omega,
        window_s,
        overlap,
        taper=taper,
        detrend=detrend,
        segments=segments,
        band_average=band_average,
        slope_of=0 if slope_correction else None,
    )
    if slope_correction:
        sp = slope_corrected([sp])[0]
    H, g2, eps = response_from_spectra(sp)
    return FrequencyResponse(
        name=name,
        input=input,
        output=output,
        omega=sp.omega,
        H=H,
        coherence=g2,
        random_error=eps,
        method={
            "estimator": "H1",
            "windows_s": [sp.window_s],
            "overlap": overlap,
            "taper": taper,
            "detrend": detrend,
            "band_average": band_average,
            "slope_correction": slope_correction,
            "n_windows": [sp.n_windows],
            "n_d": sp.n_d.tolist(),
        },
    )
