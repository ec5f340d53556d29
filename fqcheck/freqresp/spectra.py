"""Auto and cross spectra on an arbitrary frequency grid.

The Fourier transform of each tapered window is evaluated exactly at the requested
frequencies (rad/s), never interpolated from FFT bins::

    X_w(omega) = sum_n w[n] (x[n] - trend) exp(-j omega n dt)

by the chirp-z transform (``scipy.signal.czt``) when the frequencies are uniformly
spaced and by the exact sum, evaluated as a factorised matrix product, otherwise. One-sided spectral
densities per rad/s (so that the integral over omega from 0 to infinity is the
variance), averaged over the K windows::

    G_xy(omega) = 2 dt / (2 pi S2 K) * sum_k conj(X_k(omega)) Y_k(omega),   S2 = sum_n w[n]^2

This is Welch's "density" scaling (Welch 1967; ``scipy.signal.welch``) divided by
2 pi to turn per-Hz into per-rad/s; it cancels in H1 and in the coherence.

Band averaging (Daniell smoothing, Bendat & Piersol, Random Data, 4th ed., Sec. 11.5):
when the grid is coarser than the window's resolution d_omega = 2 pi / T_win, each
grid point omega_k averages the transform at M = floor(cell_k / d_omega) frequencies
spaced d_omega apart and placed symmetrically about omega_k (cell_k: the distance
between the geometric midpoints to the neighbouring grid points). Their centroid is
omega_k itself, so a linear phase (a delay) is not biased.

Windows never straddle a join of concatenated sweeps: they are laid inside each
segment ``[start, stop)``; a segment shorter than the window gives no window.
Within a segment of L samples the K = ceil((L - N) / step) + 1 windows of N samples
are spread evenly from the first to the last sample, so the whole segment is used
and the actual overlap is at least the nominal one.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import signal

from fqcheck.errors import DataError
from fqcheck.freqresp.blas import one_blas_thread

Segments = Sequence[tuple[int, int]]


@dataclass(frozen=True)
class Spectra:
    """Averaged spectral densities of the channels ``x[0..m-1]`` on ``omega``.

    ``G[i, j, k]`` = G_{x_i x_j}(omega_k) = E[conj(X_i) X_j] (units_i units_j per rad/s);
    ``n_d[k]`` is the effective number of independent averages (time overlap and band
    averaging, see :func:`effective_averages`); ``n_windows`` the number of windows.
    """

    omega: np.ndarray
    G: np.ndarray
    n_d: np.ndarray
    n_windows: int
    window_s: float
    overlap: float
    taper: str
    # (rad/s)^2 at each omega: the taper kernel's second moment as the data see it
    # (``conditioning.slope_corrected``); None: the stationary value 4 pi^2 / (3 T^2)
    taper_second_moment: np.ndarray | None = None


def taper_window(n: int, taper: str = "hann") -> np.ndarray:
    """Symmetric taper of ``n`` samples (``scipy.signal.get_window``, fftbins=False).

    ``"hann"`` (default), ``"hamming"``, ``"boxcar"`` (rectangular) or any scipy window name.
    """
    try:
        return np.asarray(signal.get_window(taper, n, fftbins=False), dtype=float)
    except (ValueError, TypeError) as exc:
        raise DataError(f"unknown taper {taper!r}", key="taper") from exc


def window_starts(segments: Segments, n_win: int, overlap: float) -> list[int]:
    """Start indices of the windows of ``n_win`` samples inside every segment."""
    if not 0.0 <= overlap < 1.0:
        raise DataError(f"overlap must be in [0, 1), got {overlap}", key="overlap")
    step = max(1, round(n_win * (1.0 - overlap)))
    starts: list[int] = []
    for a, b in segments:
        length = b - a
        if length < n_win:
            continue
        k = int(np.ceil((length - n_win) / step)) + 1
        if k == 1:
            starts.append(a)
        else:
            starts.extend(round(a + i * (length - n_win) / (k - 1)) for i in range(k))
    return starts


def _overlap_correlation(w: np.ndarray, shift: int) -> float:
    """rho(shift) = sum w[n] w[n + shift] / sum w^2 (Welch 1967, Eq. 12)."""
    if shift >= len(w):
        return 0.0
    return float(np.dot(w[: len(w) - shift], w[shift:]) / np.dot(w, w))


def effective_windows(w: np.ndarray, starts: Sequence[int]) -> float:
    """Equivalent number of independent windows for overlapped, tapered windows.

    For white data the variance of the averaged periodogram is that of
    K_eff = K^2 / sum_{i,j} rho^2(|s_i - s_j|) independent ones (Welch 1967, Eq. 12
    generalised to arbitrary starts s_i); rho is the taper's overlap correlation.
    Windows in different segments (or far apart) do not overlap and count fully.
    """
    s = np.asarray(sorted(starts), dtype=int)
    k = len(s)
    if k == 0:
        return 0.0
    n = len(w)
    # rho(d) for every shift d = 0 .. n-1: the taper's autocorrelation (one FFT)
    size = 1 << int(np.ceil(np.log2(2 * n)))
    spec = np.fft.rfft(w, size)
    acf = np.fft.irfft(spec * np.conj(spec), size)[:n]
    rho2 = (acf / acf[0]) ** 2
    d = s[None, :] - s[:, None]
    d = d[(d > 0) & (d < n)]
    return float(k * k / (k + 2.0 * float(np.sum(rho2[d]))))


def band_correlation_factor(w: np.ndarray, m: int) -> float:
    """Equivalent independent count of ``m`` adjacent DFT frequencies spaced 2 pi / T apart.

    Adjacent frequencies of a tapered transform are correlated (white data):
    rho_f(l) = |sum w^2 exp(-j 2 pi l n / N)| / sum w^2 (Hann: 2/3 for l = 1);
    m_eff = m^2 / sum_{i,j} rho_f^2(|i - j|).
    """
    return float(band_correlation_factors(w, np.array([m]))[0])


def band_correlation_factors(w: np.ndarray, ms: np.ndarray) -> np.ndarray:
    """:func:`band_correlation_factor` for every count in ``ms`` (one FFT of w^2)."""
    ms = np.asarray(ms, dtype=int)
    top = max(int(ms.max()), 1)
    w2 = w * w
    rho2 = (np.abs(np.fft.fft(w2))[:top] / w2.sum()) ** 2
    out = np.empty(len(ms))
    for i, m in enumerate(ms):
        if m <= 1:
            out[i] = float(max(m, 0))
            continue
        lags = np.arange(1, m)
        out[i] = m * m / (m + 2.0 * float(np.sum((m - lags) * rho2[1:m])))
    return out


def _is_uniform(omega: np.ndarray) -> bool:
    if len(omega) < 3:
        return False
    d = np.diff(omega)
    return bool(np.allclose(d, d[0], rtol=1e-9, atol=0.0))


# Working memory of one block of the factorised product (rows x A x 2F doubles), and the
# inner length B: 128 keeps the product's inner dimension long enough for BLAS to run at
# speed (B ~ sqrt(N) makes it skinny and 2-4x slower at the campaigns' window lengths).
_BLOCK_BYTES = 32 * 2**20
_INNER = 128


def _direct(x: np.ndarray, dt: float, omega: np.ndarray) -> np.ndarray:
    """sum_n x[r, n] exp(-j omega_f n dt) for real or complex rows x (R, N), exactly.

    With n = a B + b (a = 0 .. A - 1, b = 0 .. B - 1)::

        X_r(omega) = sum_a exp(-j omega a B dt) sum_b x_r[a B + b] exp(-j omega b dt)

    The inner sums of every row and block a are one real matrix product with the table
    [cos | -sin](omega b dt) (B x 2F); the outer sum weights them with the A x F table of
    exp(-j omega a B dt). R N F multiply-adds as the plain DFT, but no N x F kernel is
    built; both tables are exact to rounding (relative error ~1e-13 at 10^4 rad of
    phase, tested against the defining sum). Rows go in blocks that keep the
    intermediate within 32 MB, so memory does not grow with the number of windows.
    """
    if np.iscomplexobj(x):
        return _direct(np.ascontiguousarray(x.real), dt, omega) + 1j * _direct(
            np.ascontiguousarray(x.imag), dt, omega
        )
    r, n = x.shape
    f = len(omega)
    b = min(n, _INNER)
    a = -(-n // b)
    pad = a * b - n
    lo_phase = np.outer(np.arange(b) * dt, omega)
    lo = np.hstack([np.cos(lo_phase), -np.sin(lo_phase)])  # (B, 2F)
    hi = np.exp(-1j * np.outer(np.arange(a) * (b * dt), omega))  # (A, F)
    rows_per_block = max(1, _BLOCK_BYTES // (8 * a * 2 * f))
    out = np.empty((r, f), dtype=complex)
    with one_blas_thread():
        for r0 in range(0, r, rows_per_block):
            blk = np.asarray(x[r0 : r0 + rows_per_block], dtype=float)
            if pad:
                blk = np.concatenate([blk, np.zeros((blk.shape[0], pad))], axis=1)
            p = (blk.reshape(-1, b) @ lo).reshape(blk.shape[0], a, 2 * f)
            out[r0 : r0 + rows_per_block] = np.einsum(
                "raf,af->rf", p[:, :, :f], hi
            ) + 1j * np.einsum("raf,af->rf", p[:, :, f:], hi)
    return out


def dft(x: np.ndarray, dt: float, omega: np.ndarray) -> np.ndarray:
    """X(omega) = sum_n x[..., n] exp(-j omega n dt) along the last axis, omega in rad/s.

    Chirp-z transform (``scipy.signal.czt``) on a uniform grid; otherwise the exact sum
    evaluated as a factorised matrix product (:func:`_direct`). Both are the transform at
    the given frequencies, not FFT bins interpolated.
    """
    x = np.asarray(x)
    omega = np.asarray(omega, dtype=float)
    n = x.shape[-1]
    f = len(omega)
    if f == 0:
        return np.zeros((*x.shape[:-1], 0), dtype=complex)
    if _is_uniform(omega):
        dw = omega[1] - omega[0]
        a = np.exp(1j * omega[0] * dt)
        ww = np.exp(-1j * dw * dt)
        return np.asarray(signal.czt(x, m=f, w=ww, a=a, axis=-1))
    flat = x.reshape(-1, n)
    return _direct(flat, dt, omega).reshape(*x.shape[:-1], f)


def _band_transform(
    x: np.ndarray, dt: float, omega: np.ndarray, m_sub: np.ndarray, d_omega: float
) -> tuple[np.ndarray, np.ndarray]:
    """Transforms at the band-averaging frequencies of every grid point.

    Grid point k gets m_sub[k] frequencies |omega_k + (i - (m - 1) / 2) d_omega|, all
    transformed in one call of :func:`dft`. Returns (X (..., F), owner of each (F,)).
    """
    owner = np.repeat(np.arange(len(omega)), m_sub)
    start = np.concatenate([[0], np.cumsum(m_sub)[:-1]])
    i = np.arange(int(m_sub.sum())) - start[owner]
    f = np.abs(omega[owner] + (i - (m_sub[owner] - 1) / 2.0) * d_omega)
    return dft(x, dt, f), owner


def _cells(omega: np.ndarray) -> np.ndarray:
    """Width of each grid point's cell: between geometric midpoints to its neighbours."""
    if len(omega) == 1:
        return np.zeros(1)
    lo = np.empty_like(omega)
    hi = np.empty_like(omega)
    mid = np.sqrt(omega[:-1] * omega[1:]) if omega[0] > 0 else 0.5 * (omega[:-1] + omega[1:])
    lo[1:] = mid
    hi[:-1] = mid
    lo[0] = omega[0] - (mid[0] - omega[0])
    hi[-1] = omega[-1] + (omega[-1] - mid[-1])
    return np.asarray(hi - lo)


def _detrend(seg: np.ndarray, detrend: str) -> np.ndarray:
    if detrend == "constant":
        return seg - seg.mean(axis=-1, keepdims=True)
    if detrend == "linear":
        return np.asarray(signal.detrend(seg, axis=-1, type="linear"))
    if detrend == "none":
        return seg
    raise DataError(
        f"detrend must be 'constant', 'linear' or 'none', got {detrend!r}", key="detrend"
    )


def spectra(
    channels: Sequence[np.ndarray],
    sample_rate_hz: float,
    omega: np.ndarray,
    window_s: float,
    overlap: float = 0.8,
    *,
    taper: str = "hann",
    detrend: str = "constant",
    segments: Segments | None = None,
    band_average: bool = True,
    slope_of: int | None = None,
) -> Spectra:
    """Averaged auto and cross spectral densities of ``channels`` on the grid ``omega``.

    ``window_s`` is the window length T_win in s; ``overlap`` the fraction shared by
    consecutive windows (default 0.8); ``detrend`` is removed from every window before
    the taper (``"constant"`` mean, ``"linear"``, ``"none"``); ``segments`` the
    ``[start, stop)`` sample ranges of concatenated sweeps (default: one record).
    ``slope_of=i`` appends two more channels: channel i tapered by the taper's first and
    second time derivatives dw/dt (1/s) and d^2w/dt^2 (1/s^2, central differences): the
    regressor of the taper-slope correction and the measure of the kernel's second moment
    as these data see it (:mod:`fqcheck.freqresp.conditioning`).
    """
    if sample_rate_hz <= 0 or not np.isfinite(sample_rate_hz):
        raise DataError(
            f"sample_rate_hz must be positive, got {sample_rate_hz}", key="sample_rate_hz"
        )
    data = np.vstack([np.asarray(c, dtype=float).ravel() for c in channels])
    n_total = data.shape[1]
    if not np.all(np.isfinite(data)):
        raise DataError("channels contain NaN or infinite values", key="channels")
    omega = np.asarray(omega, dtype=float).ravel()
    if omega.size == 0 or np.any(omega < 0) or np.any(np.diff(omega) <= 0):
        raise DataError("omega must be non-negative and strictly increasing", key="omega")
    dt = 1.0 / sample_rate_hz
    n_win = round(window_s * sample_rate_hz)
    if n_win < 4:
        raise DataError(f"window_s={window_s} s is shorter than 4 samples", key="window_s")
    segs = [(0, n_total)] if segments is None else [(int(a), int(b)) for a, b in segments]
    for a, b in segs:
        if not 0 <= a < b <= n_total:
            raise DataError(f"segment [{a}, {b}) is outside the {n_total} samples", key="segments")
    starts = window_starts(segs, n_win, overlap)
    if not starts:
        longest = max(b - a for a, b in segs) * dt
        raise DataError(
            f"window_s={window_s} s is longer than the longest segment ({longest:.1f} s)",
            key="window_s",
        )
    w = taper_window(n_win, taper)
    s2 = float(np.dot(w, w))
    idx = np.asarray(starts)[:, None] + np.arange(n_win)[None, :]
    detrended = _detrend(data[:, idx], detrend)  # (m, K, N)
    segs_data = detrended * w
    if slope_of is not None:
        if not 0 <= slope_of < data.shape[0]:
            raise DataError(f"slope_of={slope_of} is not a channel index", key="slope_of")
        w_dot = np.gradient(w, dt)
        w_ddot = np.gradient(w_dot, dt)
        segs_data = np.concatenate([segs_data, (detrended[slope_of] * w_dot)[None],
                                    (detrended[slope_of] * w_ddot)[None]], axis=0)

    d_omega = 2.0 * np.pi / (n_win * dt)
    if band_average:
        m_sub = np.maximum(1, np.floor(_cells(omega) / d_omega)).astype(int)
    else:
        m_sub = np.ones(len(omega), dtype=int)
    X, owner = _band_transform(segs_data, dt, omega, m_sub, d_omega)  # (m, K, F)

    n_ch = segs_data.shape[0]
    scale = 2.0 * dt / (2.0 * np.pi * s2 * len(starts))
    G_sub = np.einsum("ikf,jkf->ijf", np.conj(X), X) * scale
    G = np.zeros((n_ch, n_ch, len(omega)), dtype=complex)
    for i in range(n_ch):
        for j in range(n_ch):
            G[i, j] = np.bincount(owner, weights=G_sub[i, j].real, minlength=len(omega)) + 1j * (
                np.bincount(owner, weights=G_sub[i, j].imag, minlength=len(omega))
            )
    G /= m_sub
    # DC and Nyquist terms are not doubled in a one-sided density.
    nyq = np.pi * sample_rate_hz
    edge = (omega == 0) | np.isclose(omega, nyq)
    G[:, :, edge] /= 2.0

    k_eff = effective_windows(w, starts)
    n_d = k_eff * band_correlation_factors(w, m_sub)
    return Spectra(
        omega=omega,
        G=G,
        n_d=n_d,
        n_windows=len(starts),
        window_s=n_win * dt,
        overlap=overlap,
        taper=taper,
    )
