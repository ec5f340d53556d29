"""The one statistics rule: a claim passes, fails or is inconclusive at a stated confidence.

A claim says that some true quantities x lie in a region R: a frequency-response
difference inside the MUAD envelopes at every frequency of a band, a parameter difference
inside +/- a tolerance, the parameters of a criterion inside the required Level's region.
From the data come estimates x_hat with 1-sigma errors. With S the (1 - alpha) confidence
set of x (alpha = 1 - confidence)::

    pass           S lies inside R                       (the data show the claim)
    fail           a part of S lies wholly outside R     (the data show the claim false)
    inconclusive   neither

Boxes (envelope and tolerance claims, n intervals at once): x_i in x_hat_i +/- c sigma_i,

    c = Phi^-1(1 - alpha' / 2),   alpha' = 1 - (1 - alpha)^(1/n)          (Sidak 1967)

Sidak's inequality makes the box's coverage at least 1 - alpha for jointly normal errors of
any correlation, so P(pass | claim false) <= alpha and P(fail | claim true) <= alpha.
Regions (a criterion Level): the ellipsoid (x - x_hat)' Sigma^-1 (x - x_hat) <=
chi2_d(1 - alpha) of the d uncertain inputs (Sigma from the fit's standard errors and
correlations), explored on its surface and two inner shells.

Limits (docs/statistics.md): the errors are those the estimates carry, the frequency
response's random error (Bendat & Piersol eps_r) and the LOES standard errors; a bias they
do not include is not covered. Errors are taken as normal (log gain and phase; fine for
eps_r below about 0.2).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

PASS, FAIL, INCONCLUSIVE = "pass", "fail", "inconclusive"
OUTCOMES = (PASS, FAIL, INCONCLUSIVE)
DEFAULT_CONFIDENCE = 0.95


def check_confidence(confidence: float) -> float:
    if not (isinstance(confidence, int | float) and 0.5 <= confidence < 1.0):
        raise ValueError(f"confidence must be in [0.5, 1), got {confidence!r}")
    return float(confidence)


def sidak_multiplier(confidence: float, n_intervals: int) -> float:
    """c such that n two-sided intervals x_hat +/- c sigma hold together with probability
    >= ``confidence`` (Sidak's inequality, jointly normal errors)."""
    confidence = check_confidence(confidence)
    n = max(int(n_intervals), 1)
    alpha_each = -math.expm1(math.log(confidence) / n)  # 1 - confidence^(1/n), accurately
    return float(stats.norm.isf(alpha_each / 2.0))


def region_radius(confidence: float, dimensions: int) -> float:
    """sqrt(chi2_d quantile): the Mahalanobis radius of the (confidence) ellipsoid."""
    return float(math.sqrt(stats.chi2.ppf(check_confidence(confidence), max(dimensions, 1))))


def combine(outcomes: Sequence[str]) -> str:
    """A claim of several parts: fail if any part fails, pass if every part passes."""
    if any(o == FAIL for o in outcomes):
        return FAIL
    if outcomes and all(o == PASS for o in outcomes):
        return PASS
    return INCONCLUSIVE


def more_data_factor(sigma: float, c: float, margin: float) -> float:
    """How many times the record length (or the number of sweeps) must grow for the
    interval x_hat +/- c sigma to clear a boundary ``margin`` away from x_hat, if x_hat
    stays where it is: the random error of a frequency response (and of a parameter
    fitted to it) falls as 1/sqrt(averages), so the factor is (c sigma / margin)^2.
    Infinite when the estimate is on the wrong side (margin <= 0)."""
    if not margin > 0:
        return math.inf
    return max(1.0, (c * sigma / margin) ** 2)


def more_data_text(factor: float) -> str:
    if not math.isfinite(factor):
        return ""
    if factor < 1.05:
        return "a little more data"
    return f"about {factor:.1f}x the record length (or {math.ceil(factor)}x the sweeps)"


# --- intervals: parameter and value tolerances (two one-sided tests) --------------------


@dataclass(frozen=True)
class IntervalClaim:
    """|x| <= tolerance for one difference x, judged with the interval x_hat +/- c sigma."""

    name: str
    estimate: float
    sigma: float
    tolerance: float
    multiplier: float
    outcome: str

    @property
    def low(self) -> float:
        return self.estimate - self.multiplier * self.sigma

    @property
    def high(self) -> float:
        return self.estimate + self.multiplier * self.sigma

    def factor(self) -> float:
        return more_data_factor(self.sigma, self.multiplier, self.tolerance - abs(self.estimate))


def interval_claims(
    names: Sequence[str],
    estimates: Sequence[float],
    sigmas: Sequence[float],
    tolerances: Sequence[float],
    confidence: float,
    n_intervals: int | None = None,
) -> tuple[IntervalClaim, ...]:
    """Equivalence tests of every difference against its tolerance, simultaneously.

    Each is a pair of one-sided tests (Schuirmann 1987) on the interval x_hat +/- c sigma,
    c the Sidak multiplier over all of them (or over ``n_intervals``, when these are part
    of a larger simultaneous set): pass when the interval lies within [-tolerance,
    tolerance], fail when it lies wholly outside, else inconclusive. An unknown sigma
    (NaN) can show nothing.
    """
    c = sidak_multiplier(confidence, len(names) if n_intervals is None else n_intervals)
    out = []
    for name, x, s, tol in zip(names, estimates, sigmas, tolerances, strict=True):
        s = float(s)
        if not math.isfinite(s) or not math.isfinite(x):
            outcome = INCONCLUSIVE
        elif abs(x) + c * s <= tol:
            outcome = PASS
        elif abs(x) - c * s > tol:
            outcome = FAIL
        else:
            outcome = INCONCLUSIVE
        out.append(IntervalClaim(name, float(x), s, float(tol), c, outcome))
    return tuple(out)


def significant_differences(
    estimates: Sequence[float], sigmas: Sequence[float], confidence: float
) -> tuple[bool, ...]:
    """Which differences the data show to be nonzero, simultaneously: |x_hat| > c sigma."""
    c = sidak_multiplier(confidence, len(estimates))
    return tuple(bool(math.isfinite(s) and abs(x) > c * s)
                 for x, s in zip(estimates, sigmas, strict=True))


# --- regions: a Level over the confidence ellipsoid of a criterion's inputs -------------


def _directions(d: int) -> np.ndarray:
    """Unit vectors covering the d-sphere: +/- axes, and for d >= 2 a deterministic
    spread (d = 2: every 5 deg; d >= 3: a Fibonacci / quasi-random set)."""
    if d == 1:
        return np.array([[1.0], [-1.0]])
    if d == 2:
        a = np.radians(np.arange(0.0, 360.0, 5.0))
        return np.column_stack([np.cos(a), np.sin(a)])
    axes = np.vstack([np.eye(d), -np.eye(d)])
    if d == 3:
        n = 200
        i = np.arange(n) + 0.5
        phi = np.arccos(1 - 2 * i / n)
        theta = np.pi * (1 + 5**0.5) * i
        pts = np.column_stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi),
                               np.cos(phi)])
    else:
        rng = np.random.default_rng(20261218)  # fixed: the same points every run
        pts = rng.standard_normal((100 * d, d))
        pts /= np.linalg.norm(pts, axis=1, keepdims=True)
    return np.vstack([axes, pts])


def ellipsoid_points(center: np.ndarray, covariance: np.ndarray, radius: float) -> np.ndarray:
    """Points on the surface of (x - c)' C^-1 (x - c) <= radius^2 and on the shells at
    1/3 and 2/3 of it (rows), for a positive semi-definite C."""
    center = np.asarray(center, dtype=float)
    cov = np.asarray(covariance, dtype=float)
    w, v = np.linalg.eigh(0.5 * (cov + cov.T))
    root = v * np.sqrt(np.clip(w, 0.0, None))  # C = root root'
    u = _directions(center.size)
    shells = [u * r for r in (radius, 2 * radius / 3, radius / 3)]
    return np.asarray(center + np.vstack(shells) @ root.T)


@dataclass(frozen=True)
class RegionClaim:
    """The outcomes of a criterion over the confidence ellipsoid of its inputs."""

    nominal: int | bool
    best: int | bool  # best Level (lowest number) or True if any point passes
    worst: int | bool
    outcome: str
    radius: float
    n_points: int


def level_region_claim(
    level_of: Callable[[np.ndarray], int],
    center: np.ndarray,
    covariance: np.ndarray,
    required_level: int,
    confidence: float,
) -> RegionClaim:
    """The Level range over the ellipsoid and the outcome of 'Level <= required'."""
    radius = region_radius(confidence, len(center))
    pts = ellipsoid_points(center, covariance, radius)
    levels = [level_of(np.asarray(center, dtype=float))] + [level_of(p) for p in pts]
    best, worst = min(levels), max(levels)
    outcome = PASS if worst <= required_level else FAIL if best > required_level else (
        INCONCLUSIVE)
    return RegionClaim(levels[0], best, worst, outcome, radius, len(levels))


def pass_fail_region_claim(
    passes: Callable[[np.ndarray], bool],
    center: np.ndarray,
    covariance: np.ndarray,
    confidence: float,
) -> RegionClaim:
    """A pass/fail criterion over the ellipsoid: pass if it passes everywhere in it."""
    radius = region_radius(confidence, len(center))
    pts = ellipsoid_points(center, covariance, radius)
    results = [bool(passes(np.asarray(center, dtype=float)))] + [bool(passes(p)) for p in pts]
    outcome = PASS if all(results) else FAIL if not any(results) else INCONCLUSIVE
    return RegionClaim(results[0], any(results), all(results), outcome, radius, len(results))
