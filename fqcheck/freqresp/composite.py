"""Multi-window composite frequency response (the idea of CIFER's COMPOSITE).

Tischler & Remple, *Aircraft and Rotorcraft System Identification*, 2nd ed. (2012),
Ch. 8: responses from several window lengths are combined at each frequency so that
long windows carry the low frequencies (resolution) and short ones the high
frequencies (many averages, low random error). fqcheck's rule, exactly:

1. Each window T_i gives the spectra G_uu,i, G_yy,i, G_uy,i (same density scaling,
   so they are directly comparable), its coherence gamma_i^2, its effective number
   of averages n_i and its random error eps_i (Bendat & Piersol). With
   ``slope_correction`` (default) these are the spectra of input and output conditioned
   on the input tapered by the taper's time derivative, with n_i - 1 averages
   (:func:`fqcheck.freqresp.conditioning.slope_corrected`): a tapered window of a system
   with memory is not the system applied to the tapered input,
   w (g * u) = g * (w u) + (s g) * (w' u) + ..., so Y_w = G X_w + j G' X_w' + ... A sweep
   holds each frequency at one time, and where that time lies on the taper's slope (the
   top of the band at the end of every sweep, where every window's taper falls) plain H1
   reads G + j G' <X_w' X_w*> / <|X_w|^2>: a phase error (d ln|G| / d omega) w'/w and a
   gain error (group delay) w'/w -- the phase lead at the top of the band that made the
   equivalent delay 10 ms short (``benchmarks/loes_accuracy.py``). Regressing Y_w on X_w
   and X_w' per frequency removes it; on a stationary random input it costs the one
   average (about 10 % in phase RMS, tests/freqresp/test_composite_weights.py).
2. A window contributes at omega only where it holds at least ``min_periods``
   (default 1) periods: omega >= 2 pi min_periods / T_i. Below the limit of every
   window the longest window is used alone (and ``method["omega_supported_min"]``
   says where the support starts).
3. Weights, ``weighting=``:

   * ``"correlated"`` (default): at each omega the convex weights (w_i >= 0,
     sum w_i = 1) that minimise the mean-square error of sum w_i H_i,
     w' (R o s s' + b b') w (:func:`min_mse_weights`). s_i^2 = var_i is the random
     error of H_i from the incoherent output power smoothed along log omega; b_i the
     resolution bias 2 x |H''| sigma_i^2 / 2 (Bendat & Piersol, *Random Data*, 4th ed.,
     Sec. 8.5 / 9.1), sigma_i^2 the second moment of window i's spectral kernel (Hann
     plus the band-averaging cell); R_ij = sqrt(2 sigma_i sigma_j / (sigma_i^2 +
     sigma_j^2)) the correlation of two Gaussian smoothings of one noisy spectrum: all
     windows use the same data, so a long window's error contains most of a short
     one's. |H''| comes from the least-variance composite (b = 0) by a local quadratic
     whose noise allowance treats that composite's errors as correlated over its
     kernel width (:func:`curvature` with ``kernel_sd``).
   * ``"bias"`` (the rule before 2026-12): w_i = 1 / (var_i + b_i^2) (independent
     windows), |H''| from the coherence-weighted first pass, errors independent.
   * ``"coherence"``: the inverse variances w_i = 1 / eps_i^2 = 2 n_i gamma_i^2 /
     (1 - gamma_i^2), with gamma_i^2 first corrected for its small-sample bias,
     gamma_u^2 = max(0, (gamma_i^2 - 1/n_i) / (1 - 1/n_i)) (Carter, Knapp & Nuttall
     1973: the bias of the coherence estimate is about (1 - gamma^2)^2 / n_d).
4. The composite spectra are the weighted means G^c = sum w_i G_i / sum w_i; then
   H^c = G_uy^c / G_uu^c and gamma_c^2 = |G_uy^c|^2 / (G_uu^c G_yy^c) (consistent with
   H^c by construction), n_c = sum w_i n_i / sum w_i and
   eps_c = sqrt(1 - gamma_c^2) / (|gamma_c| sqrt(2 n_c)).
   Because every window uses the same data, the estimates are strongly correlated and
   n_c is not the sum of the n_i: eps_c is about the error of the best window there
   (re-flown 717 column records, 16 seeds, q/col_force 0.3-10 rad/s: RMS of
   |H/H_true - 1| / (sqrt 2 eps_c) 1.03 with the slope correction, 1.11 without).
   ``method["kernel_sd_rad_s"]`` records sqrt(sum w_i m2_i), m2_i the second moment of
   window i's spectral kernel as the data see it (the taper's, measured by the slope
   correction, plus the band-averaging cell; signed root, it may be negative), which the
   LOES fit uses to compare like with like (``fqcheck.loes.smoothing``).
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations
from typing import NamedTuple

import numpy as np

from fqcheck.errors import DataError
from fqcheck.freqresp.conditioning import slope_corrected
from fqcheck.freqresp.estimate import random_error
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.freqresp.spectra import Spectra, _cells, spectra

_G2_CAP = 1.0 - 1e-12
WEIGHTINGS = ("correlated", "bias", "coherence")


def default_windows(record_s: float, omega_min: float, omega_max: float) -> tuple[float, ...]:
    """Default window lengths (s) for a ``record_s`` s record and the band [omega_min, omega_max].

    Longest: T_max = min(record_s / 2, 2 * (2 pi / omega_min) * 2) -- half the record
    (Tischler & Remple, Ch. 8: T_win <= T_rec / 2, so that there is still averaging),
    and no longer than 4 periods of omega_min. Then halving down to
    T_min = max(T_max / 16, 20 * 2 pi / omega_max, 2 s) (at least 20 periods of the
    highest frequency in the shortest window); at most 5 windows.
    """
    if record_s <= 0 or omega_min <= 0 or omega_max <= omega_min:
        raise DataError(
            f"need record_s > 0 and 0 < omega_min < omega_max, got {record_s}, "
            f"{omega_min}, {omega_max}",
            key="windows",
        )
    t_max = min(record_s / 2.0, 4.0 * 2.0 * np.pi / omega_min)
    t_min = max(t_max / 16.0, 20.0 * 2.0 * np.pi / omega_max, 2.0)
    out = [t_max]
    while len(out) < 5 and out[-1] / 2.0 >= t_min * 0.999:
        out.append(out[-1] / 2.0)
    return tuple(float(f"{t:.3g}") for t in sorted(out))


_HANN_BANDWIDTH2 = 4.0 * np.pi**2 / 3.0  # T^2 x second moment of the Hann spectral window


def band_second_moments(omega: np.ndarray, windows_s: np.ndarray,
                        band_average: bool = True) -> np.ndarray:
    """Second moment (rad/s)^2 of the band-averaging cell at each omega for each window
    (J, n): M lines d = 2 pi / T apart, (M^2 - 1) d^2 / 12 (0 without band averaging)."""
    t = np.asarray(windows_s, dtype=float)[:, None]
    d = 2.0 * np.pi / t
    m_sub = np.maximum(1.0, np.floor(_cells(omega)[None, :] / d))
    if not band_average:
        m_sub = np.ones_like(m_sub)
    return np.asarray((m_sub**2 - 1.0) * d**2 / 12.0)


def kernel_second_moments(omega: np.ndarray, windows_s: np.ndarray,
                          band_average: bool = True) -> np.ndarray:
    """Second moment (rad/s)^2 of each window's spectral kernel at each omega (J, n) for a
    stationary input: the Hann window's 4 pi^2 / (3 T^2) (Parseval: int w'^2 / int w^2)
    plus the band-averaging cell (:func:`band_second_moments`)."""
    t = np.asarray(windows_s, dtype=float)[:, None]
    return np.asarray(_HANN_BANDWIDTH2 / t**2
                      + band_second_moments(omega, windows_s, band_average))


def _coherence_weights(
    per_window: Sequence[Spectra], valid: np.ndarray, i_in: int, i_out: int
) -> np.ndarray:
    """Inverse-variance weights 2 n g / (1 - g), g the bias-corrected coherence (rule 3)."""
    weights = np.zeros(valid.shape)
    for i, sp in enumerate(per_window):
        guu = sp.G[i_in, i_in].real
        gyy = sp.G[i_out, i_out].real
        with np.errstate(divide="ignore", invalid="ignore"):
            g2 = np.nan_to_num(np.abs(sp.G[i_in, i_out]) ** 2 / (guu * gyy), nan=0.0)
        n = sp.n_d
        g2u = np.clip((g2 - 1.0 / n) / (1.0 - 1.0 / np.maximum(n, 1.0 + 1e-9)), 0.0, _G2_CAP)
        g2u = np.where(n <= 1.0, np.clip(g2, 0.0, _G2_CAP), g2u)
        weights[i] = np.where(valid[i], 2.0 * n * g2u / (1.0 - g2u), 0.0)
    return weights


def _kernel_correlation(omega: np.ndarray, kernel_sd: np.ndarray) -> np.ndarray:
    """Correlation of a white spectrum smoothed by Gaussian kernels (sd ``kernel_sd``)
    centred at ``omega``: sqrt(2 s_a s_b / S) exp(-(w_a - w_b)^2 / (2 S)), S = s_a^2 + s_b^2."""
    sa, sb = kernel_sd[:, None], kernel_sd[None, :]
    ss = sa**2 + sb**2
    with np.errstate(divide="ignore", invalid="ignore"):
        dw2 = (omega[:, None] - omega[None, :]) ** 2
        rho = np.sqrt(2.0 * sa * sb / ss) * np.exp(-dw2 / (2.0 * ss))
    return np.asarray(np.nan_to_num(rho, nan=1.0))


def min_mse_weights(
    var: np.ndarray, bias: np.ndarray, kernel_sd: np.ndarray, valid: np.ndarray
) -> np.ndarray:
    """Convex weights minimising the mean-square error of sum_i w_i H_i at each frequency.

    MSE(w) = w' (R o s s' + b b') w, s_i = sqrt(var_i), b_i the resolution bias (all of one
    sign: b_i ~ H'' sigma_i^2 / 2), R_ij = sqrt(2 sigma_i sigma_j / (sigma_i^2 + sigma_j^2))
    the correlation of two Gaussian smoothings (sd sigma_i, sigma_j = ``kernel_sd``) of
    the same noisy spectrum: the windows share the data, so a long window's error
    contains most of a short one's and 1/var weights would over-count it. Solved exactly
    (w >= 0, sum w = 1, only ``valid`` windows) by trying every support: on a support S
    the optimum is Q_S^-1 1 / (1' Q_S^-1 1); the constrained optimum is the feasible
    (all weights > 0) support with the least MSE 1 / (1' Q_S^-1 1). Returns (J, n).
    """
    J, n = var.shape
    sd = np.sqrt(np.where(np.isfinite(var) & (var >= 0), var, np.inf))
    sa, sb = kernel_sd[:, None, :], kernel_sd[None, :, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        R = np.nan_to_num(np.sqrt(2.0 * sa * sb / (sa**2 + sb**2)), nan=1.0)
        Q = R * sd[:, None, :] * sd[None, :, :] + bias[:, None, :] * bias[None, :, :]
    Q = np.moveaxis(Q, -1, 0)  # (n, J, J)
    usable = valid & np.isfinite(sd)
    best = np.full(n, -np.inf)  # the best 1' Q_S^-1 1 (the inverse of the least MSE)
    out = np.zeros((J, n))
    for r in range(1, J + 1):
        for sub in combinations(range(J), r):
            idx = list(sub)
            ok = usable[idx].all(axis=0)
            if not ok.any():
                continue
            q = Q[ok][:, idx][:, :, idx]
            tiny = 1e-12 * np.trace(q, axis1=1, axis2=2) + 1e-300
            q = q + tiny[:, None, None] * np.eye(r)
            try:
                x = np.linalg.solve(q, np.ones((len(q), r, 1)))[..., 0]
            except np.linalg.LinAlgError:
                continue
            total = x.sum(axis=1)
            better = np.all(x > 0, axis=1) & np.isfinite(total) & (total > best[ok])
            cols = np.flatnonzero(ok)[better]
            best[cols] = total[better]
            out[:, cols] = 0.0
            out[np.ix_(idx, cols)] = (x[better] / total[better, None]).T
    # no usable window (no coherence anywhere): the valid windows equally
    none = ~np.isfinite(best)
    out[:, none] = np.where(valid[:, none], 1.0, 0.0) / np.maximum(valid[:, none].sum(axis=0), 1)
    return out


def curvature(
    omega: np.ndarray,
    H: np.ndarray,
    sd: np.ndarray,
    span: float = 0.5,
    kernel_sd: np.ndarray | None = None,
) -> np.ndarray:
    """|H''(omega)| (per (rad/s)^2) from a weighted local quadratic, shrunk by its noise.

    At each omega_k: least squares H(w) ~ c0 + c1 (w - omega_k) + c2 (w - omega_k)^2 over
    |w - omega_k| <= span omega_k, weights 1/sd^2 (sd the standard error of |H|), residual
    variance inflation max(1, chi^2/dof); then |H''| = sqrt(max(0, |2 c2|^2 - var(2 c2)))
    so that curvature that is only noise counts as none (a delay or a flat gain).

    ``kernel_sd`` (rad/s, per point): the estimate's errors are then taken as correlated
    along omega, as those of one spectrum smoothed by Gaussian kernels of that width,
    rho_ab = sqrt(2 s_a s_b / (s_a^2 + s_b^2)) exp(-(w_a - w_b)^2 / (2 (s_a^2 + s_b^2))),
    and var(c) is the sandwich A^-1 V'W C W V A^-1 (a long window's error spans several
    grid points and would otherwise pass for curvature).
    """
    out = np.zeros(len(omega))
    wts = 1.0 / np.maximum(np.nan_to_num(sd, nan=np.inf, posinf=np.inf), 1e-300) ** 2
    wts = np.where(np.isfinite(sd) & (sd > 0), wts, 0.0)
    for k, w0 in enumerate(omega):
        s = (np.abs(omega - w0) <= span * w0) & (wts > 0)
        if s.sum() < 4:
            continue
        V = np.vander(omega[s] - w0, 3, increasing=True)
        W = wts[s] / wts[s].max()
        A = V.T @ (W[:, None] * V)
        try:
            c = np.linalg.solve(A, V.T @ (W * H[s]))
            cov = np.linalg.inv(A)
        except np.linalg.LinAlgError:
            continue
        r = H[s] - V @ c
        chi2 = float(np.sum(wts[s] * np.abs(r) ** 2)) / max(int(s.sum()) - 3, 1)
        if kernel_sd is None:
            var_c2 = cov[2, 2] / wts[s].max()
        else:
            C = _kernel_correlation(omega[s], kernel_sd[s]) * np.outer(sd[s], sd[s])
            P = cov @ (V.T * W)
            var_c2 = float((P @ C @ P.T)[2, 2])
        var2 = 4.0 * var_c2 * max(chi2, 1.0)
        out[k] = np.sqrt(max(abs(2.0 * c[2]) ** 2 - var2, 0.0))
    return out


class Combined(NamedTuple):
    """The result of :func:`combine`."""

    G: np.ndarray
    n_c: np.ndarray
    weights: np.ndarray
    valid: np.ndarray
    H: np.ndarray


def combine(
    per_window: Sequence[Spectra],
    i_in: int = 0,
    i_out: int = 1,
    min_periods: float = 1.0,
    weighting: str = "correlated",
    noise_span: float = 0.1,
    bias_factor: float = 2.0,
) -> Combined:
    """Composite (G, n_c, weights, valid, H) from the spectra of several windows (module
    rule): the composite spectral matrix G (m, m, n_omega), n_c, the normalised weights
    (n_windows, n_omega), the validity mask and H^c.
    """
    if weighting not in WEIGHTINGS:
        raise DataError(
            f"weighting must be one of {', '.join(map(repr, WEIGHTINGS))}, got {weighting!r}",
            key="weighting",
        )
    omega = per_window[0].omega
    t = np.array([sp.window_s for sp in per_window])
    valid = omega[None, :] >= (2.0 * np.pi * min_periods / t)[:, None]
    longest = int(np.argmax(t))
    none = ~valid.any(axis=0)
    valid[longest, none] = True
    nd = np.array([sp.n_d for sp in per_window])

    def normalised(w: np.ndarray) -> np.ndarray:
        w = w.copy()
        # where no valid window has any coherence, weight the valid ones by n_d alone
        zero = w.sum(axis=0) <= 0.0
        w[:, zero] = np.where(valid[:, zero], nd[:, zero], 0.0)
        return np.asarray(w / w.sum(axis=0, keepdims=True))

    def mean_h(w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        G = np.asarray(sum(w[i][None, None, :] * sp.G for i, sp in enumerate(per_window)))
        with np.errstate(divide="ignore", invalid="ignore"):
            return G, G[i_in, i_out] / G[i_in, i_in].real

    guu = np.array([sp.G[i_in, i_in].real for sp in per_window])
    gyy = np.array([sp.G[i_out, i_out].real for sp in per_window])
    guy = np.array([sp.G[i_in, i_out] for sp in per_window])
    with np.errstate(divide="ignore", invalid="ignore"):
        g2 = np.nan_to_num(np.clip(np.abs(guy) ** 2 / (guu * gyy), 0.0, 1.0), nan=0.0)
        # random error of H_i from the incoherent output power, smoothed along log omega
        # so that a window's weight does not follow its own noise at that point
        # (a window with a single average, n_d <= 1, has no noise estimate: left out)
        known = nd > 1.0 + 1e-9
        gvv = np.where(known, (1.0 - g2) * gyy * nd / np.maximum(nd - 1.0, 1e-9), 0.0)
        lw = np.log(np.maximum(omega, 1e-300))
        kern = np.exp(-0.5 * ((lw[:, None] - lw[None, :]) / noise_span) ** 2)
        gvv_s = (gvv @ kern.T) / (known @ kern.T)
        var = np.where(known, gvv_s / (nd * guu), np.inf)
    second_moment = kernel_second_moments(omega, t)
    kernel_sd = np.sqrt(second_moment)
    if weighting == "coherence":
        weights = normalised(_coherence_weights(per_window, valid, i_in, i_out))
        G, H = mean_h(weights)
        return Combined(G, np.sum(weights * nd, axis=0), weights, valid, H)

    # first pass: the composite that H'' is taken from
    if weighting == "bias":
        # the coherence-weighted composite of windows holding >= 2 periods
        first = omega[None, :] >= (4.0 * np.pi / t)[:, None]
        first[longest, ~first.any(axis=0)] = True
        weights = normalised(_coherence_weights(per_window, first & valid, i_in, i_out))
    else:
        # the least-variance composite (no bias term)
        weights = min_mse_weights(var, np.zeros_like(var), kernel_sd, valid)
    G, H = mean_h(weights)
    with np.errstate(divide="ignore", invalid="ignore"):
        n1 = np.sum(weights * nd, axis=0)
        g21 = np.abs(G[i_in, i_out]) ** 2 / (G[i_in, i_in].real * G[i_out, i_out].real)
        sd1 = np.abs(H) * random_error(np.nan_to_num(np.clip(g21, 0, 1), nan=0.0), n1)
    if weighting == "bias":
        h2 = curvature(omega, H, sd1)
    else:
        h2 = curvature(omega, H, sd1, kernel_sd=np.sqrt(np.sum(weights * second_moment, axis=0)))
    bias = bias_factor * 0.5 * h2[None, :] * second_moment
    if weighting == "bias":
        with np.errstate(divide="ignore", invalid="ignore"):
            w = np.where(valid, 1.0 / (var + bias**2), 0.0)
        weights = normalised(np.nan_to_num(w, nan=0.0, posinf=0.0))
    else:
        weights = min_mse_weights(var, bias, kernel_sd, valid)
    G, H = mean_h(weights)
    return Combined(G, np.sum(weights * nd, axis=0), weights, valid, H)


def record_windows(
    n_samples: int,
    sample_rate_hz: float,
    omega: np.ndarray,
    windows_s: Sequence[float] | None,
    segments: Sequence[tuple[int, int]] | None,
) -> tuple[list[tuple[int, int]], list[float]]:
    """(segments, sorted windows in s) of a record of ``n_samples`` for a composite on ``omega``.

    ``windows_s`` defaults to :func:`default_windows` of min(2 x longest segment, total
    length) and the grid's band; windows longer than the longest segment are dropped.
    """
    segs = [(0, n_samples)] if segments is None else [(int(a), int(b)) for a, b in segments]
    longest_s = max(b - a for a, b in segs) / sample_rate_hz
    total_s = sum(b - a for a, b in segs) / sample_rate_hz
    if windows_s is None:
        record = min(2.0 * longest_s, total_s)
        windows_s = default_windows(record, max(omega[0], 1e-3), omega[-1])
    wins = sorted(
        float(w) for w in windows_s if w * sample_rate_hz <= longest_s * sample_rate_hz + 0.5
    )
    if not wins:
        raise DataError(
            f"every window in {list(windows_s)} s is longer than the longest segment "
            f"({longest_s:.1f} s)",
            key="windows_s",
        )
    return segs, wins



def window_spectra(
    signals: Sequence[np.ndarray],
    sample_rate_hz: float,
    omega: np.ndarray,
    windows_s: Sequence[float],
    overlap: float,
    *,
    taper: str,
    detrend: str,
    segments: Sequence[tuple[int, int]],
    band_average: bool,
    slope_of: int | None = None,
) -> list[Spectra]:
    """The spectral matrices of ``signals`` for each window length (``spectra``), the
    inputs of ``combine``."""
    return [spectra(signals, sample_rate_hz, omega, w, overlap, taper=taper, detrend=detrend,
                    segments=segments, band_average=band_average, slope_of=slope_of)
            for w in windows_s]


def composite(
    u: np.ndarray,
    y: np.ndarray,
    sample_rate_hz: float,
    omega: np.ndarray,
    windows_s: Sequence[float] | None = None,
    overlap: float = 0.8,
    *,
    taper: str = "hann",
    detrend: str = "constant",
    segments: Sequence[tuple[int, int]] | None = None,
    min_periods: float = 1.0,
    weighting: str = "correlated",
    band_average: bool = True,
    slope_correction: bool = True,
    name: str = "",
    input: str = "u",
    output: str = "y",
) -> FrequencyResponse:
    """Composite H of ``y`` to ``u`` from the windows ``windows_s`` (s) on ``omega`` (rad/s).

    ``windows_s`` defaults to :func:`default_windows` of the longest segment (or half
    the record) and the grid's band. Windows longer than the longest segment are
    dropped (a window never straddles a join). ``slope_correction`` (default) removes the
    taper-slope bias of each window (module docstring, step 1). See the module docstring
    for the rule.
    """
    omega = np.asarray(omega, dtype=float)
    segs, wins = record_windows(len(np.asarray(u).ravel()), sample_rate_hz, omega, windows_s,
                                segments)
    per = window_spectra([u, y], sample_rate_hz, omega, wins, overlap, taper=taper,
                         detrend=detrend, segments=segs, band_average=band_average,
                         slope_of=0 if slope_correction else None)
    if slope_correction:
        per = slope_corrected(per)
    G, n_c, weights, _valid, H = combine(per, 0, 1, min_periods, weighting)
    guu, gyy = G[0, 0].real, G[1, 1].real
    with np.errstate(divide="ignore", invalid="ignore"):
        g2 = np.nan_to_num(np.clip(np.abs(G[0, 1]) ** 2 / (guu * gyy), 0.0, 1.0), nan=0.0)
    eps = random_error(g2, n_c)
    t_longest = max(sp.window_s for sp in per)
    # the kernel's second moment as these data see it (the taper's, measured per window by
    # the slope correction, plus the band-averaging cell); it may be negative where a
    # sweep's frequencies sit near the windows' ends; kernel_sd_rad_s is its signed root
    wins_s = np.array([sp.window_s for sp in per])
    m2 = np.array([sp.taper_second_moment if sp.taper_second_moment is not None
                   else np.full(len(omega), _HANN_BANDWIDTH2 / sp.window_s**2) for sp in per])
    m2 = m2 + band_second_moments(omega, wins_s, band_average)
    m2_c = np.sum(weights * m2, axis=0)
    kernel_sd = np.sign(m2_c) * np.sqrt(np.abs(m2_c))
    return FrequencyResponse(
        name=name,
        input=input,
        output=output,
        omega=omega,
        H=H,
        coherence=g2,
        random_error=eps,
        method={
            "estimator": "H1 composite",
            "windows_s": [sp.window_s for sp in per],
            "overlap": overlap,
            "taper": taper,
            "detrend": detrend,
            "band_average": band_average,
            "slope_correction": slope_correction,
            "min_periods": min_periods,
            "weighting": weighting,
            "n_windows": [sp.n_windows for sp in per],
            "n_d": n_c.tolist(),
            "weights": weights.tolist(),
            "kernel_sd_rad_s": kernel_sd.tolist(),
            "omega_supported_min": 2.0 * np.pi * min_periods / t_longest,
        },
    )
