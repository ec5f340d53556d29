"""Accuracy benchmark of the frequency-response stage against known systems.

Run: ``python benchmarks/freqresp_accuracy.py`` (about 10 s).

For three known systems (a short-period pitch-rate response, a 20 rad/s column
with zeta 0.41, a pure delay), each at three noise-and-turbulence levels, two
piloted-like sweeps of 100 s (50 Hz) are simulated and concatenated (two segments).
The table gives the RMS gain (dB) and phase (deg) error against the analytic
response on the grid points where *every* estimate's own coherence is >= 0.6 (the
intersection of their coherent bands, so no method chooses the points it is judged
on), for

* fqcheck's composite (default windows, 80 % overlap, Hann, band averaging),
* fqcheck's Local Polynomial Method (``lpm``, defaults),
* single-window ``scipy.signal.csd`` / ``welch`` H1 estimates (10, 20, 40 s windows,
  80 % overlap, Hann) with windows inside each sweep (never across the join, as
  fqcheck's), interpolated linearly (real and imaginary parts) to the same grid,

and the ratio estimate / best single window, the best chosen per case and per metric
(an oracle: no single window is best on every case). The former protocol's worst
ratio (composite coherence alone picks the points, scipy windows across the join) is
printed too. The sweep generator is written here (no dependency on
``examples/``); every random draw comes from a fixed seed.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from scipy import signal

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from fqcheck.data.models import TransferFunctionModel
from fqcheck.freqresp import composite, log_grid, lpm

FS = 50.0
SWEEP_S = 100.0
WELCH_WINDOWS_S = (10.0, 20.0, 40.0)
LEVELS = {  # (turbulence std, measurement-noise std) as fractions of the clean output std
    "low": (0.05, 0.02),
    "medium": (0.15, 0.05),
    "high": (0.35, 0.10),
}


def piloted_sweep(
    duration_s: float, fs: float, omega_lo: float, omega_hi: float, rng: np.random.Generator
) -> np.ndarray:
    """A pilot-like sweep: 3 s trim, two long cycles at omega_lo, then an exponential
    increase to omega_hi with a jittered frequency (+-15 %, slow), a jittered amplitude
    (+-25 %), a little pilot remnant (2 % white-ish noise) and 3 s of trim at the end."""
    n = round(duration_s * fs)
    t = np.arange(n) / fs
    t_trim = 3.0
    t_low = 2.0 * 2.0 * np.pi / omega_lo
    t_end = duration_s - t_trim
    omega = np.full(n, omega_lo)
    rising = t > t_trim + t_low
    frac = np.clip((t - t_trim - t_low) / (t_end - t_trim - t_low), 0.0, 1.0)
    omega[rising] = omega_lo * (omega_hi / omega_lo) ** frac[rising]

    def slow_noise(scale: float, corner_hz: float) -> np.ndarray:
        b, a = signal.butter(2, corner_hz / (fs / 2.0))
        x = signal.filtfilt(b, a, rng.standard_normal(n))
        return 1.0 + scale * x / np.std(x)

    omega = omega * np.clip(slow_noise(0.15, 0.05), 0.6, 1.4)
    phase = np.cumsum(omega) / fs
    amp = np.clip(slow_noise(0.25, 0.1), 0.3, 1.7) / (1.0 + 0.3 * np.log10(omega / omega_lo))
    u = amp * np.sin(phase)
    active = (t >= t_trim) & (t <= t_end)
    u = np.where(active, u, 0.0)
    # taper the start and end of the active part over 1 s (a pilot does not jump)
    ramp = np.clip(np.minimum(t - t_trim, t_end - t) / 1.0, 0.0, 1.0)
    u = u * ramp
    remnant = signal.lfilter(*signal.butter(1, 2.0 / (fs / 2.0)), rng.standard_normal(n))
    return np.asarray(u + 0.02 * remnant / np.std(remnant))


SYSTEMS = {
    "short period q": (
        TransferFunctionModel((2.0, 1.4), (1.0, 2 * 0.6 * 1.5, 1.5**2), 0.1),
        (0.3, 12.0),
    ),
    "column 20 rad/s": (
        TransferFunctionModel((400.0,), (1.0, 2 * 0.41 * 20.0, 400.0), 0.0),
        (0.5, 40.0),
    ),
    "pure delay 0.1 s": (TransferFunctionModel((1.0,), (1.0,), 0.1), (0.3, 20.0)),
}


def record(model: TransferFunctionModel, band: tuple[float, float], level: str, seed: int):
    rng = np.random.default_rng(seed)
    turb, noise = LEVELS[level]
    us, ys = [], []
    for _ in range(2):
        u = piloted_sweep(SWEEP_S, FS, band[0], band[1], rng)
        t = np.arange(len(u)) / FS
        y = model.simulate(t, u)
        sy = np.std(y)
        # turbulence: white noise through a first-order gust filter, corner 1 rad/s
        b, a = signal.bilinear([1.0], [1.0, 1.0], FS)
        d = signal.lfilter(b, a, rng.standard_normal(len(u)))
        y = y + turb * sy * d / np.std(d) + noise * sy * rng.standard_normal(len(u))
        us.append(u)
        ys.append(y)
    n = len(us[0])
    return np.concatenate(us), np.concatenate(ys), ((0, n), (n, 2 * n))


def welch_h1(
    u: np.ndarray, y: np.ndarray, window_s: float, omega: np.ndarray, segs
) -> tuple[np.ndarray, np.ndarray]:
    """scipy H1 and coherence, windows inside each segment (spectra averaged over the
    segments by their window counts), interpolated linearly (re, im) to ``omega``."""
    n = round(window_s * FS)
    step = n - int(0.8 * n)
    acc = [0.0, 0.0, 0.0]
    count = 0
    for a, b in segs:
        k = (b - a - n) // step + 1
        f, pxy = signal.csd(u[a:b], y[a:b], FS, window="hann", nperseg=n, noverlap=n - step)
        _, pxx = signal.welch(u[a:b], FS, window="hann", nperseg=n, noverlap=n - step)
        _, pyy = signal.welch(y[a:b], FS, window="hann", nperseg=n, noverlap=n - step)
        acc = [acc[0] + k * pxy, acc[1] + k * pxx, acc[2] + k * pyy]
        count += k
    pxy, pxx, pyy = (x / count for x in acc)
    h = pxy / pxx
    g2 = np.abs(pxy) ** 2 / (pxx * pyy)
    w = 2 * np.pi * f
    H = np.interp(omega, w, h.real) + 1j * np.interp(omega, w, h.imag)
    return np.asarray(H), np.asarray(np.interp(omega, w, g2))


def rms_errors(H: np.ndarray, H_true: np.ndarray, mask: np.ndarray) -> tuple[float, float]:
    ratio = H[mask] / H_true[mask]
    gain = 20 * np.log10(np.abs(ratio))
    phase = np.degrees(np.angle(ratio))
    return float(np.sqrt(np.mean(gain**2))), float(np.sqrt(np.mean(phase**2)))


def main() -> int:
    t0 = time.time()
    names = ("composite", "lpm")
    header = (
        f"{'system':17s} {'level':7s} {'pts':>4s} | "
        + " | ".join(f"{n:>13s}" for n in names)
        + " | "
        + " | ".join(f"{f'welch {w:.0f} s':>13s}" for w in WELCH_WINDOWS_S)
        + " | "
        + " | ".join(f"{f'{n} ratio':>15s}" for n in names)
    )
    print(
        "RMS error vs analytic response, gain dB / phase deg, on the points where EVERY "
        "estimate's own coherence is >= 0.6"
    )
    print(header)
    print("-" * len(header))
    worst = dict.fromkeys(names, 0.0)
    worst_old = 0.0
    seed = 1
    for sys_name, (model, band) in SYSTEMS.items():
        for level in LEVELS:
            u, y, segs = record(model, band, level, seed)
            seed += 1
            omega = log_grid(band[0], band[1], 30)
            H_true = model.evaluate(omega)
            est = {
                "composite": composite(u, y, FS, omega, None, 0.8, segments=segs),
                "lpm": lpm(u, y, FS, omega, segments=segs),
            }
            singles = [welch_h1(u, y, w, omega, segs) for w in WELCH_WINDOWS_S]
            mask = np.logical_and.reduce(
                [fr.coherence >= 0.6 for fr in est.values()] + [g2 >= 0.6 for _, g2 in singles]
            )
            errs = {n: rms_errors(fr.H, H_true, mask) for n, fr in est.items()}
            s_err = [rms_errors(H, H_true, mask) for H, _ in singles]
            best_g = min(e[0] for e in s_err)
            best_p = min(e[1] for e in s_err)
            ratios = {n: (e[0] / best_g, e[1] / best_p) for n, e in errs.items()}
            for n in names:
                worst[n] = max(worst[n], *ratios[n])
            # the former protocol: composite coherence alone chooses the points
            old = est["composite"].coherence >= 0.6
            c_old = rms_errors(est["composite"].H, H_true, old)
            s_old = [rms_errors(H, H_true, old) for H, _ in singles]
            worst_old = max(
                worst_old,
                c_old[0] / min(e[0] for e in s_old),
                c_old[1] / min(e[1] for e in s_old),
            )
            print(
                f"{sys_name:17s} {level:7s} {int(mask.sum()):4d} | "
                + " | ".join(f"{errs[n][0]:5.2f} / {errs[n][1]:5.2f}" for n in names)
                + " | "
                + " | ".join(f"{e[0]:5.2f} / {e[1]:5.2f}" for e in s_err)
                + " | "
                + " | ".join(f"{ratios[n][0]:6.2f} / {ratios[n][1]:5.2f}" for n in names)
            )
    for n in names:
        print(f"worst ratio {n} / best single window: {worst[n]:.2f} (goal <= 0.70)")
    print(f"(composite, former protocol -- its own coherence picks the points: {worst_old:.2f})")
    print(f"windows: default_windows of the record; elapsed {time.time() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
