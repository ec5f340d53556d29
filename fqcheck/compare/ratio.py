"""The ratio of two frequency responses on a common coherent grid.

    R(j omega) = H_candidate(j omega) / H_baseline(j omega)
    gain_db = 20 log10 |R|,  phase_deg = angle(R) (continuous, branch nearest 0)

Only frequencies where both responses are coherent (gamma^2 >= threshold) and
inside both responses' bands are kept; the candidate is interpolated (gain dB
and unwrapped phase, linear in log omega) onto the baseline's grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fqcheck.freqresp.response import FrequencyResponse


@dataclass(frozen=True)
class ResponseRatio:
    omega: np.ndarray  # rad/s
    gain_db: np.ndarray  # candidate / baseline
    phase_deg: np.ndarray


def _interp_log(omega_to: np.ndarray, omega_from: np.ndarray, values: np.ndarray) -> np.ndarray:
    return np.interp(np.log(omega_to), np.log(omega_from), values)


def response_ratio(
    baseline: FrequencyResponse,
    candidate: FrequencyResponse,
    *,
    coherence_threshold: float = 0.6,
    band: tuple[float, float] | None = None,
) -> ResponseRatio:
    """Candidate / baseline on the baseline grid where both are coherent (and inside ``band``)."""
    wb = baseline.omega
    lo = max(wb[0], candidate.omega[0])
    hi = min(wb[-1], candidate.omega[-1])
    if band is not None:
        lo, hi = max(lo, band[0]), min(hi, band[1])
    keep = (wb >= lo) & (wb <= hi) & baseline.coherent(coherence_threshold)
    coh_c = _interp_log(wb, candidate.omega, candidate.coherence)
    keep &= coh_c >= coherence_threshold
    w = wb[keep]
    if w.size == 0:
        empty = np.zeros(0)
        return ResponseRatio(empty, empty, empty)
    gain_b = baseline.gain_db[keep]
    gain_c = _interp_log(w, candidate.omega, candidate.gain_db)
    phase_b = baseline.phase_deg[keep]
    phase_c = _interp_log(w, candidate.omega, candidate.phase_deg)
    dphase = np.degrees(np.unwrap(np.radians(phase_c - phase_b)))
    # a whole-turn offset between the two unwrapped phases is not a difference
    dphase -= 360.0 * np.round(np.median(dphase) / 360.0)
    return ResponseRatio(w, np.asarray(gain_c - gain_b), np.asarray(dphase))


def seed_cost(gain_db: np.ndarray, phase_deg: np.ndarray, omega: np.ndarray,
              band: tuple[float, float], *, K: float = 0.02, n_points: int = 20) -> float:
    """The seed's Eq. 3 applied to a difference: sum dG^2 + K dphi^2 at ``n_points``
    log-spaced frequencies over ``band`` (interpolated in log omega); NaN if the
    difference does not cover the band."""
    if omega.size < 2 or omega[0] > band[0] * 1.0001 or omega[-1] < band[1] * 0.9999:
        return float("nan")
    pts = np.geomspace(band[0], band[1], n_points)
    dg = _interp_log(pts, omega, gain_db)
    dp = _interp_log(pts, omega, phase_deg)
    return float(np.sum(dg**2) + K * np.sum(dp**2))
