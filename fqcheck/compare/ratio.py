"""The ratio of two frequency responses on a common coherent grid.

    R(j omega) = H_candidate(j omega) / H_baseline(j omega)
    gain_db = 20 log10 |R|,  phase_deg = angle(R) (continuous, branch nearest 0)

Only frequencies where both responses are coherent (gamma^2 >= threshold) and
inside both responses' bands are kept; the candidate is interpolated (gain dB
and unwrapped phase, linear in log omega) onto the baseline's grid.

The random error of the ratio combines both responses' normalised random errors
eps_r (Bendat & Piersol, Sec. 9.2): sigma_G = (20 / ln 10) eps_r dB and
sigma_phi = arcsin(min(eps_r, 1)) deg for each side, added in quadrature (for display);
claims use the simultaneous band of :meth:`ResponseRatio.band`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fqcheck.criteria.bands import DifferenceBand, frf_band
from fqcheck.freqresp.response import FrequencyResponse

DB_PER_NEPER = 20.0 / np.log(10.0)  # 8.686 dB per unit of relative gain error


@dataclass(frozen=True)
class ResponseRatio:
    omega: np.ndarray  # rad/s
    gain_db: np.ndarray  # candidate / baseline
    phase_deg: np.ndarray
    gain_sigma_db: np.ndarray | None = None  # 1-sigma random error of gain_db (NaN: unknown)
    phase_sigma_deg: np.ndarray | None = None  # 1-sigma random error of phase_deg
    # every baseline grid point inside the band and both responses' ranges, coherent or not
    grid_omega: np.ndarray | None = None
    # each side's coherence and normalised random error at the points (for the bands)
    coherence_baseline: np.ndarray | None = None
    coherence_candidate: np.ndarray | None = None
    eps_baseline: np.ndarray | None = None
    eps_candidate: np.ndarray | None = None

    def band(self, confidence: float) -> DifferenceBand:
        """The ratio's simultaneous confidence band (:func:`fqcheck.criteria.bands.frf_band`)."""
        n = self.omega.size
        ones, zeros = np.ones(n), np.zeros(n)
        return frf_band(
            ones if self.coherence_baseline is None else self.coherence_baseline,
            zeros if self.eps_baseline is None else self.eps_baseline,
            ones if self.coherence_candidate is None else self.coherence_candidate,
            zeros if self.eps_candidate is None else self.eps_candidate,
            self.gain_db, confidence)


def _sigmas(eps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    eps = np.asarray(eps, dtype=float)
    with np.errstate(invalid="ignore"):
        phase = np.degrees(np.arcsin(np.minimum(eps, 1.0)))
    return DB_PER_NEPER * eps, phase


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
    in_band = (wb >= lo) & (wb <= hi)
    keep = in_band & baseline.coherent(coherence_threshold)
    coh_c = _interp_log(wb, candidate.omega, candidate.coherence)
    keep &= coh_c >= coherence_threshold
    w = wb[keep]
    grid = wb[in_band]
    if w.size == 0:
        empty = np.zeros(0)
        return ResponseRatio(empty, empty, empty, empty, empty, grid, empty, empty, empty,
                             empty)
    gain_b = baseline.gain_db[keep]
    gain_c = _interp_log(w, candidate.omega, candidate.gain_db)
    phase_b = baseline.phase_deg[keep]
    phase_c = _interp_log(w, candidate.omega, candidate.phase_deg)
    dphase = np.degrees(np.unwrap(np.radians(phase_c - phase_b)))
    # a whole-turn offset between the two unwrapped phases is not a difference
    dphase -= 360.0 * np.round(np.median(dphase) / 360.0)
    eps_b = baseline.random_error[keep]
    eps_c = _interp_log(w, candidate.omega, candidate.random_error)
    gs_b, ps_b = _sigmas(eps_b)
    gs_c, ps_c = _sigmas(eps_c)
    return ResponseRatio(w, np.asarray(gain_c - gain_b), np.asarray(dphase),
                         np.hypot(gs_b, gs_c), np.hypot(ps_b, ps_c), grid,
                         baseline.coherence[keep], coh_c[keep], eps_b, eps_c)
