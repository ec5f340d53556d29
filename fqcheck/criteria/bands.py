"""Simultaneous confidence bands of frequency responses and of differences between them.

An H1 estimate H_hat from n_d independent averages, coherence gamma^2, lies with
probability 1 - a inside the circle (Goodman 1957; Bendat & Piersol, Random Data, 4th ed.,
Eq. 9.90)::

    |H - H_hat|^2 <= 2 / (2 n_d - 2) F_{2, 2 n_d - 2}(1 - a) (1 - gamma^2) / gamma^2 |H_hat|^2

The relative radius rho = |H - H_hat| / |H_hat| bounds the gain to 20 log10(1 +/- rho) dB
and the phase to +/- asin(rho). n_d is the estimate's own effective count, from its
normalised random error eps_r = sqrt(1 - gamma^2) / (|gamma| sqrt(2 n_d)) (the composite's
weights included): n_d = (1 - gamma^2) / (2 gamma^2 eps_r^2). The F quantile carries the
heavy tails of few averages that a normal band misses (measured in
``benchmarks/verdict_oc.py``: z-scores of identical aircraft 4 sigma out in 0.4-0.7 % of the
points of turbulent records, against 0.006 % for a normal). For large n_d,
rho -> eps_r sqrt(-2 ln a).

A difference R = H_c / H_b of independent estimates lies in::

    |R| / |R_hat| in [(1 - rho_c) / (1 + rho_b), (1 + rho_c) / (1 - rho_b)]
    |arg R - arg R_hat| <= asin(rho_b) + asin(rho_c)

whenever both H lie in their circles. Simultaneity over N circles: each at a = alpha / N
(Bonferroni: valid whatever the dependence between frequencies).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats

DB_PER_NEPER = 20.0 / np.log(10.0)


def effective_averages(coherence: np.ndarray, random_error: np.ndarray) -> np.ndarray:
    """n_d = (1 - gamma^2) / (2 gamma^2 eps_r^2); inf for an exact response (eps_r = 0)."""
    g2 = np.clip(np.asarray(coherence, dtype=float), 0.0, 1.0)
    eps = np.asarray(random_error, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        n = (1.0 - g2) / (2.0 * g2 * eps * eps)
    return np.where(eps == 0.0, np.inf, np.where(np.isfinite(n), n, 0.0))


def relative_radius(coherence: np.ndarray, random_error: np.ndarray, alpha_each: float
                    ) -> np.ndarray:
    """rho of each point's (1 - alpha_each) confidence circle; inf where the estimate
    can show nothing (n_d <= 1, coherence 0, an unknown error), 0 for an exact response."""
    g2 = np.clip(np.asarray(coherence, dtype=float), 0.0, 1.0)
    eps = np.asarray(random_error, dtype=float)
    n_d = effective_averages(g2, eps)
    out = np.full(g2.shape, np.inf)
    exact = (eps == 0.0) | (n_d == np.inf)
    out[exact] = 0.0
    ok = ~exact & np.isfinite(eps) & (n_d > 1.0) & (g2 > 0.0)
    if np.any(ok):
        dof = 2.0 * n_d[ok] - 2.0
        f = stats.f.isf(alpha_each, 2.0, dof)
        out[ok] = np.sqrt(2.0 / dof * f * (1.0 - g2[ok]) / g2[ok])
    return out


@dataclass(frozen=True)
class DifferenceBand:
    """The simultaneous confidence band of a difference (gain dB, phase deg) per point:
    gain in [gain_low_db, gain_high_db], phase in phase_deg +/- phase_half_deg."""

    gain_low_db: np.ndarray
    gain_high_db: np.ndarray
    phase_half_deg: np.ndarray

    def select(self, mask: np.ndarray) -> DifferenceBand:
        return DifferenceBand(self.gain_low_db[mask], self.gain_high_db[mask],
                              self.phase_half_deg[mask])


def ratio_band(gain_db: np.ndarray, rho_baseline: np.ndarray, rho_candidate: np.ndarray
               ) -> DifferenceBand:
    """The band of R = H_c / H_b from the two circles (module docstring)."""
    g = np.asarray(gain_db, dtype=float)
    rb = np.asarray(rho_baseline, dtype=float)
    rc = np.asarray(rho_candidate, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        low = np.where((rc < 1.0) & np.isfinite(rb),
                       g + 20.0 * np.log10((1.0 - np.minimum(rc, 1.0)) / (1.0 + rb)), -np.inf)
        high = np.where((rb < 1.0) & np.isfinite(rc),
                        g + 20.0 * np.log10((1.0 + rc) / (1.0 - np.minimum(rb, 1.0))), np.inf)
    half = np.where((rb < 1.0) & (rc < 1.0),
                    np.degrees(np.arcsin(np.minimum(rb, 1.0)) + np.arcsin(np.minimum(rc, 1.0))),
                    np.inf)
    return DifferenceBand(low, high, half)


def normal_band(gain_db: np.ndarray, gain_sigma_db: np.ndarray | None,
                phase_sigma_deg: np.ndarray | None, multiplier: float) -> DifferenceBand:
    """x +/- c sigma for errors known to be normal (NaN sigma: unknown, an infinite band)."""
    g = np.asarray(gain_db, dtype=float)

    def half(s: np.ndarray | None) -> np.ndarray:
        if s is None:
            return np.zeros(g.shape)
        a = np.asarray(s, dtype=float)
        return np.where(np.isfinite(a), multiplier * a, np.inf)

    hg, hp = half(gain_sigma_db), half(phase_sigma_deg)
    return DifferenceBand(g - hg, g + hg, hp)


def frf_band(coherence_b: np.ndarray, eps_b: np.ndarray, coherence_c: np.ndarray,
             eps_c: np.ndarray, gain_db: np.ndarray, confidence: float) -> DifferenceBand:
    """The simultaneous (``confidence``) band of a ratio of two measured (or model)
    responses at n points: n circles per measured side, each at (1 - confidence) / (the
    number of circles); an exact side (a model, eps_r = 0) has none."""
    n = max(len(np.asarray(gain_db)), 1)
    measured = sum(bool(np.any(np.asarray(e, dtype=float) != 0.0)) for e in (eps_b, eps_c))
    alpha_each = (1.0 - confidence) / (max(measured, 1) * n)
    return ratio_band(gain_db, relative_radius(coherence_b, eps_b, alpha_each),
                      relative_radius(coherence_c, eps_c, alpha_each))
