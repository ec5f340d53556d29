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
    # the seed's cost and rating, parameters from the statistically weighted misfit
    "weighted": CostConvention(name="weighted", objective="weighted", tag="[seed]"),
}
OBJECTIVES = ("cost", "weighted")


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
    if conv.objective not in OBJECTIVES:
        raise FitError(f"convention {name}: objective must be one of {', '.join(OBJECTIVES)}, "
                       f"got {conv.objective!r}", key="convention.objective")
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
    weight: np.ndarray  # norm * W_i (the weighted objective: c_i / sigma_gain_db^2)
    n_dropped: int = 0
    n_interpolated: int = 0  # cost points not on the response's grid (interpolated)
    kernel_sd: np.ndarray | None = None  # rad/s, the estimate's spectral kernel (smoothing)
    correlation: np.ndarray | None = None  # of the errors between the points (m x m)
    phase_weight: float | None = None  # K of the residual; None: the convention's K

    def smoothing(self) -> np.ndarray:
        """The kernel sd at the points, rad/s (zeros: no smoothing)."""
        return np.zeros(len(self.omega)) if self.kernel_sd is None else self.kernel_sd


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
    sd = np.interp(lp, lw, kernel_sd(fr)[idx])
    n = len(pts)
    norm = 20.0 / n if conv.normalise_20_over_n else 1.0
    weight = norm * (cifer_weight(coh) if conv.coherence_weighting else np.ones(n))
    return Measured(
        label=label, omega=pts,
        gain_db=np.interp(lp, lw, g), phase_deg=np.interp(lp, lw, ph), coherence=coh,
        sigma_gain_db=DB_PER_EPS * eps, sigma_phase_deg=DEG_PER_EPS * eps,
        weight=weight, n_dropped=int(conv.n_points - n), n_interpolated=n_interp, kernel_sd=sd,
        correlation=error_correlation(pts, sd),
    )


def _method_array(fr: FrequencyResponse, key: str) -> np.ndarray | None:
    v = fr.method.get(key) if fr.source != "model" else None
    if v is None:
        return None
    arr = np.asarray(v, dtype=float)
    return arr if arr.shape == fr.omega.shape else None


def kernel_sd(fr: FrequencyResponse) -> np.ndarray:
    """The estimate's spectral-kernel sd at each point (rad/s): ``method["kernel_sd_rad_s"]``
    of a composite (signed: the root of a second moment that may be negative, ``smoothing``),
    0 where unknown (a model, an estimate that does not record it)."""
    arr = _method_array(fr, "kernel_sd_rad_s")
    if arr is None:
        return np.zeros(len(fr.omega))
    return np.where(np.isfinite(arr), arr, 0.0)


def error_correlation(omega: np.ndarray, sd: np.ndarray) -> np.ndarray:
    """Correlation of the estimate's errors at two points, as of one white spectrum smoothed
    by Gaussian kernels of sd s_a, s_b (the composite's model, ``freqresp.composite``):
    rho_ab = sqrt(2 s_a s_b / S) exp(-(w_a - w_b)^2 / (2 S)), S = s_a^2 + s_b^2; the identity
    where the kernels are unknown (s = 0)."""
    sa, sb = np.abs(sd)[:, None], np.abs(sd)[None, :]
    ss = sa**2 + sb**2
    with np.errstate(divide="ignore", invalid="ignore"):
        rho = np.sqrt(2.0 * sa * sb / ss) * np.exp(-((omega[:, None] - omega[None, :]) ** 2)
                                                   / (2.0 * ss))
    rho = np.where(ss > 0, rho, 0.0)
    np.fill_diagonal(rho, 1.0)
    return np.asarray(np.nan_to_num(rho, nan=0.0))


WEIGHTED_NOISE_SPAN = 0.1  # sd in ln omega of the smoothing of eps^2 (the weights)


def prepare_weighted(fr: FrequencyResponse, label: str, fit_range: tuple[float, float],
                     threshold: float) -> Measured:
    """The weighted objective's points: every coherent grid point of ``fr`` in the range,
    residuals sqrt(c_k) dG / sigma_G and sqrt(c_k) dphi / sigma_phi, sigma from eps_r
    (eps_r^2 smoothed along ln omega so that a point's weight does not follow its own
    noise), c_k = 1 / sum_j R_kj the share of independent information of a point whose
    error is correlated with its neighbours' (R: :func:`error_correlation`; 1 for points
    a kernel apart). A full generalised least squares r' R^-1 r is not used: R of smooth
    kernels is nearly singular (condition ~1e13 on a 30-per-decade grid) and its inverse
    fits the noise of differences. FitError where eps_r is not known (a model response)."""
    lo, hi = check_range(fit_range)
    idx, w, g, ph = coherent_points(fr, threshold)
    inside = (w >= lo * (1 - 1e-12)) & (w <= hi * (1 + 1e-12))
    eps_all = fr.random_error[idx]
    ok = inside & np.isfinite(eps_all) & (eps_all > 0)
    if int(ok.sum()) < MIN_COHERENT_POINTS:
        raise FitError(
            f"response {label!r}: the weighted objective needs the random error at "
            f"{MIN_COHERENT_POINTS} or more coherent points in the fit range [{lo:g}, {hi:g}] "
            f"rad/s, found {int(ok.sum())} (a model response has none: use the seed "
            "convention)", key="convention")
    lw = np.log(w)
    kern = np.exp(-0.5 * ((lw[ok][:, None] - lw[ok][None, :]) / WEIGHTED_NOISE_SPAN) ** 2)
    eps = np.sqrt((kern @ eps_all[ok] ** 2) / kern.sum(axis=1))
    sd = kernel_sd(fr)[idx][ok]
    corr = error_correlation(w[ok], sd)
    share = 1.0 / corr.sum(axis=1)
    sig_g = DB_PER_EPS * eps
    return Measured(
        label=label, omega=w[ok], gain_db=g[ok], phase_deg=ph[ok],
        coherence=fr.coherence[idx][ok], sigma_gain_db=sig_g, sigma_phase_deg=DEG_PER_EPS * eps,
        weight=share / sig_g**2, kernel_sd=sd, correlation=corr,
        phase_weight=(DB_PER_EPS / DEG_PER_EPS) ** 2,
    )


def branch_offset(measured_phase_deg: np.ndarray, loes_phase_deg: np.ndarray) -> np.ndarray:
    """Multiple of 360 deg to add to the measured phase (per row for 2-D LOES input)."""
    d = np.mean(loes_phase_deg - measured_phase_deg, axis=-1, keepdims=True)
    return np.asarray(360.0 * np.round(d / 360.0))


def residuals(m: Measured, conv: CostConvention, loes_gain_db: np.ndarray,
              loes_phase_deg: np.ndarray) -> np.ndarray:
    """Residual vector(s) [sqrt(w) dG, sqrt(w K) dphi]; rows for 2-D input (K: the
    convention's, or ``m.phase_weight``)."""
    dg = m.gain_db - loes_gain_db
    dp = m.phase_deg + branch_offset(m.phase_deg, loes_phase_deg) - loes_phase_deg
    sw = np.sqrt(m.weight)
    k = conv.K if m.phase_weight is None else m.phase_weight
    return np.concatenate([sw * dg, np.sqrt(k) * sw * dp], axis=-1)
