"""The LOES match cost and the measured response at the cost points.

    C = norm * sum_i W_i [ (G_HOS - G_LOES)_i^2 + K (phi_HOS - phi_LOES)_i^2 ]      (seed Eqs. 2-3)

gain G in dB, phase phi in deg, at ``n_points`` frequencies log-spaced between the
fit range's ends.  Conventions (``convention(name, **overrides)``):

- ``seed``     K = 0.02, norm = 1, W = 1; good <= 25, acceptable <= 50 [seed]
- ``mil1797a`` K = 0.02, norm = 20/n, W = 1; same thresholds [1src: MIL-STD-1797A
               App. B as transcribed with Notice 3 PDF page 829]
- ``dryden``   K = 0.0175, norm = 20/n, W = 1; same thresholds [1src: the NASA Dryden
               toolbox's LoesCost.m, weightP 0.0175 x 20/n]
- ``cifer``    K = 0.01745, norm = 20/n, W = [1.58 (1 - exp(-gamma^2))]^2;
               good <= 50, acceptable <= 100 [unverified]

The measured response is interpolated to the cost points linearly in log omega
(gain dB and phase unwrapped over the coherent points), using only points with
coherence >= threshold.  The measured phase is moved by the multiple of 360 deg
that minimises the mean difference to the LOES phase: a branch offset is not a
mismatch.  The least-squares residual vector is
r = [sqrt(norm W_i) dG_i, sqrt(norm W_i K) dphi_i], so C = |r|^2.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from fqcheck.errors import FitError
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.result import CostConvention

MIN_COHERENT_POINTS = 5
DB_PER_EPS = 20.0 / np.log(10.0)  # sigma_gain_dB ~ 8.686 eps_r
DEG_PER_EPS = 180.0 / np.pi  # sigma_phase_deg ~ 57.3 eps_r

CONVENTIONS: dict[str, CostConvention] = {
    "seed": CostConvention(tag="[seed]"),
    "mil1797a": CostConvention(name="mil1797a", K=0.02, normalise_20_over_n=True,
                               tag="[1src]"),
    "dryden": CostConvention(name="dryden", K=0.0175, normalise_20_over_n=True, tag="[1src]"),
    "cifer": CostConvention(name="cifer", K=0.01745, normalise_20_over_n=True,
                            coherence_weighting=True, good_max=50.0, acceptable_max=100.0,
                            tag="[unverified]"),
}


def convention(name: str = "seed", **overrides: object) -> CostConvention:
    """The named cost convention, with any field replaced (e.g. ``n_points=30``)."""
    from fqcheck.loes.forms import suggest

    if name not in CONVENTIONS:
        raise FitError(f"unknown cost convention {name!r}{suggest(name, list(CONVENTIONS))}; "
                       f"valid: {', '.join(CONVENTIONS)}", key="convention")
    base = CONVENTIONS[name]
    valid = set(base.__dataclass_fields__)
    for k in overrides:
        if k not in valid:
            raise FitError(f"unknown cost convention option {k!r}{suggest(k, sorted(valid))}",
                           key=f"convention.{k}")
    conv = replace(base, **overrides)  # type: ignore[arg-type]
    if conv.n_points < 2 or conv.K < 0:
        raise FitError(f"convention {name}: n_points must be >= 2 and K >= 0", key="convention")
    return conv


def cifer_weight(coherence: np.ndarray) -> np.ndarray:
    """CIFER coherence weight W_gamma = [1.58 (1 - exp(-gamma^2))]^2 [unverified]."""
    return np.asarray((1.58 * (1.0 - np.exp(-np.asarray(coherence)))) ** 2)


@dataclass(frozen=True)
class Measured:
    """A measured response at the cost points of one fit."""

    label: str
    omega: np.ndarray
    gain_db: np.ndarray
    phase_deg: np.ndarray
    coherence: np.ndarray
    sigma_gain_db: np.ndarray  # NaN where the random error is unknown
    sigma_phase_deg: np.ndarray
    weight: np.ndarray  # norm * W_i
    n_dropped: int = 0
    n_interpolated: int = 0  # cost points not on the response's grid (interpolated)


def coherent_points(fr: FrequencyResponse, threshold: float
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Indices, omega, gain dB and phase deg (unwrapped over these points only, on the
    branch of ``fr.phase_deg`` at the first one) of the coherent, finite, nonzero points."""
    H = fr.H
    ok = fr.coherent(threshold) & np.isfinite(H) & (np.abs(H) > 0) & (fr.omega > 0)
    idx = np.flatnonzero(ok)
    if idx.size == 0:
        return idx, idx.astype(float), idx.astype(float), idx.astype(float)
    ph = np.degrees(np.unwrap(np.angle(H[idx])))
    ph += 360.0 * np.round((fr.phase_deg[idx[0]] - ph[0]) / 360.0)
    return idx, fr.omega[idx], 20.0 * np.log10(np.abs(H[idx])), ph


def cost_frequencies(fit_range: tuple[float, float] | list[float],
                     convention: CostConvention | None = None) -> np.ndarray:
    """The ``n_points`` cost frequencies of a fit, log-spaced over ``fit_range`` (rad/s,
    both ends included).  Identify the response at them (``freqresp.identify(...,
    include=cost_frequencies(...))``) and the fit uses the estimate there, not an
    interpolation: the pipeline does so for every fit."""
    lo, hi = check_range((fit_range[0], fit_range[1]))
    n = (convention or CostConvention()).n_points
    return np.asarray(np.logspace(np.log10(lo), np.log10(hi), n))


def check_range(fit_range: tuple[float, float]) -> tuple[float, float]:
    try:
        lo, hi = float(fit_range[0]), float(fit_range[1])
    except (TypeError, ValueError, IndexError) as e:
        raise FitError(f"fit range must be two frequencies [lo, hi] in rad/s, got {fit_range!r}",
                       key="range") from e
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise FitError(f"fit range must satisfy 0 < lo < hi (rad/s), got [{lo:g}, {hi:g}]",
                       key="range")
    return lo, hi


def prepare(fr: FrequencyResponse, label: str, fit_range: tuple[float, float],
            conv: CostConvention, threshold: float) -> Measured:
    """Interpolate ``fr`` to the cost points; FitError when the range holds fewer than
    five coherent points."""
    lo, hi = check_range(fit_range)
    if lo >= fr.omega[-1] or hi <= fr.omega[0]:
        raise FitError(
            f"response {label!r}: the fit range [{lo:g}, {hi:g}] rad/s lies outside the "
            f"response's band {fr.omega[0]:.3g}-{fr.omega[-1]:.3g} rad/s", key="range",
            hint="choose a range inside the band the data support")
    idx, w, g, ph = coherent_points(fr, threshold)
    inside = (w >= lo) & (w <= hi)
    if int(inside.sum()) < MIN_COHERENT_POINTS:
        raise FitError(
            f"response {label!r}: only {int(inside.sum())} points with coherence >= "
            f"{threshold:g} in the fit range [{lo:g}, {hi:g}] rad/s (need at least "
            f"{MIN_COHERENT_POINTS}); data span {fr.omega[0]:g}-{fr.omega[-1]:g} rad/s",
            key="range",
        )
    # Keep one coherent neighbour beyond each end so the ends can be interpolated.
    first, last = np.flatnonzero(inside)[[0, -1]]
    sel = slice(max(first - 1, 0), min(last + 2, len(w)))
    w, g, ph, idx = w[sel], g[sel], ph[sel], idx[sel]
    pts = cost_frequencies((lo, hi), conv)
    keep = (pts >= w[0] * (1 - 1e-12)) & (pts <= w[-1] * (1 + 1e-12))
    pts = pts[keep]
    # cost points the response was not estimated at are interpolated (a notebook fit on
    # the default grid; the pipeline estimates every response at its fits' cost points)
    on_grid = np.min(np.abs(np.log(fr.omega[:, None] / pts[None, :])), axis=0) <= 1e-12
    n_interp = int(np.count_nonzero(~on_grid))
    lw, lp = np.log(w), np.log(pts)
    coh = np.interp(lp, lw, fr.coherence[idx])
    eps = np.interp(lp, lw, fr.random_error[idx])
    n = len(pts)
    norm = 20.0 / n if conv.normalise_20_over_n else 1.0
    weight = norm * (cifer_weight(coh) if conv.coherence_weighting else np.ones(n))
    return Measured(
        label=label, omega=pts,
        gain_db=np.interp(lp, lw, g), phase_deg=np.interp(lp, lw, ph), coherence=coh,
        sigma_gain_db=DB_PER_EPS * eps, sigma_phase_deg=DEG_PER_EPS * eps,
        weight=weight, n_dropped=int(conv.n_points - n), n_interpolated=n_interp,
    )


def branch_offset(measured_phase_deg: np.ndarray, loes_phase_deg: np.ndarray) -> np.ndarray:
    """Multiple of 360 deg to add to the measured phase (per row for 2-D LOES input)."""
    d = np.mean(loes_phase_deg - measured_phase_deg, axis=-1, keepdims=True)
    return np.asarray(360.0 * np.round(d / 360.0))


def residuals(m: Measured, conv: CostConvention, loes_gain_db: np.ndarray,
              loes_phase_deg: np.ndarray) -> np.ndarray:
    """Residual vector(s) [sqrt(w) dG, sqrt(w K) dphi]; rows for 2-D input."""
    dg = m.gain_db - loes_gain_db
    dp = m.phase_deg + branch_offset(m.phase_deg, loes_phase_deg) - loes_phase_deg
    sw = np.sqrt(m.weight)
    return np.concatenate([sw * dg, np.sqrt(conv.K) * sw * dp], axis=-1)
