"""Composite: window rule, defaults, and the SIDPAC fdoe_example reference data."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy import io, signal

from fqcheck.freqresp import composite, default_windows, log_grid
from tests.sidpac import sidpac_file


def test_default_windows_follow_the_rule() -> None:
    w = default_windows(300.0, 0.1, 20.0)
    assert max(w) == pytest.approx(min(150.0, 8 * np.pi / 0.1), rel=1e-2)
    assert min(w) >= 20 * 2 * np.pi / 20.0 * 0.99
    assert all(b / a == pytest.approx(2.0, rel=1e-2) for a, b in itertools.pairwise(w))
    assert len(w) <= 5


def test_windows_only_contribute_with_enough_periods() -> None:
    rng = np.random.default_rng(5)
    u = rng.standard_normal(10000)
    y = 2.0 * u + 0.3 * rng.standard_normal(10000)
    omega = log_grid(0.2, 10.0)
    fr = composite(u, y, 50.0, omega, [10.0, 40.0])
    weights = np.array(fr.method["weights"])  # type: ignore[arg-type]
    periods = float(fr.method["min_periods"])  # type: ignore[arg-type]
    assert periods == 1.0
    short_ok = omega >= periods * 2 * np.pi / 10.0
    assert np.all(weights[0, ~short_ok] == 0.0)
    assert np.all(weights[0, short_ok] > 0.0)
    np.testing.assert_allclose(weights.sum(axis=0), 1.0)
    assert np.all(np.abs(np.abs(fr.H) / 2.0 - 1.0) <= 4.0 * fr.random_error)


def _welch_h1(u: np.ndarray, y: np.ndarray, fs: float, window_s: float, omega: np.ndarray):
    n = round(window_s * fs)
    f, pxy = signal.csd(u, y, fs, window="hann", nperseg=n, noverlap=int(0.8 * n))
    _, pxx = signal.welch(u, fs, window="hann", nperseg=n, noverlap=int(0.8 * n))
    h = pxy / pxx
    w = 2 * np.pi * f
    return np.interp(omega, w, h.real) + 1j * np.interp(omega, w, h.imag)


def _rms(H: np.ndarray, H_true: np.ndarray, mask: np.ndarray) -> tuple[float, float]:
    r = H[mask] / H_true[mask]
    return (
        float(np.sqrt(np.mean((20 * np.log10(np.abs(r))) ** 2))),
        float(np.sqrt(np.mean(np.degrees(np.angle(r)) ** 2))),
    )


@pytest.fixture(scope="module")
def fdoe() -> dict[str, np.ndarray]:
    d = io.loadmat(sidpac_file("fdoe_example.mat"))
    z = d["z"] if "z" in d else d["Z"]
    t = np.ravel(d["t"])
    fs = 1.0 / float(np.median(np.diff(t)))
    assert fs == pytest.approx(32.0, rel=1e-6)
    assert np.allclose(np.diff(t), 1 / fs, rtol=1e-6)
    return {"u": np.ravel(d["u"]), "z": np.ravel(z), "ytrue": np.ravel(d["ytrue"]), "fs": fs}


def _truth(omega: np.ndarray) -> np.ndarray:
    s = 1j * omega
    return (0.4 * s + 0.1) * np.exp(-0.2 * s) / (s**2 + 0.9 * s + 2.0)


def test_fdoe_noise_free_output_recovers_the_true_system(fdoe: dict) -> None:
    """Noise-free ``ytrue``: what is left is leakage. The taper-slope correction halves it
    (measured 0.32 dB / 2.17 deg without it, 0.13 / 1.01 with it)."""
    omega = log_grid(0.3, 6.0)
    fr = composite(fdoe["u"], fdoe["ytrue"], fdoe["fs"], omega)
    plain = composite(fdoe["u"], fdoe["ytrue"], fdoe["fs"], omega, slope_correction=False)
    mask = fr.coherence >= 0.8
    gain, phase = _rms(fr.H, _truth(omega), mask)
    g0, p0 = _rms(plain.H, _truth(omega), mask)
    print(f"\nfdoe ytrue: composite {fr.method['windows_s']} s: {gain:.2f} dB, {phase:.2f} deg RMS"
          f" (without the slope correction {g0:.2f} / {p0:.2f})")
    assert mask.sum() >= 0.8 * len(omega)
    assert gain <= 0.2
    assert phase <= 1.5
    assert gain < 0.6 * g0 and phase < 0.6 * p0


def test_fdoe_noisy_output_composite_beats_every_single_window(fdoe: dict) -> None:
    """Noisy ``z``. Its noise is correlated with the input (r = -0.21 between z - ytrue and
    u), so most of every H1 estimate's error here is a bias they share, not random error.
    The composite's weights (plain H1 windows, ``slope_correction=False``) beat every
    single window; the default, which spends one average per window on the taper-slope
    correction, beats every window in gain and is within 2 % of the best in phase
    (measured: 1.22 dB / 6.57 deg against the 40 s window's 1.40 / 6.49)."""
    omega = log_grid(0.3, 6.0)
    H_true = _truth(omega)
    for slope, phase_margin in ((False, 1.0), (True, 1.02)):
        fr = composite(fdoe["u"], fdoe["z"], fdoe["fs"], omega, slope_correction=slope)
        mask = fr.coherence >= 0.8
        gain, phase = _rms(fr.H, H_true, mask)
        print(f"\nfdoe z ({mask.sum()} points with coherence >= 0.8), slope correction {slope}")
        print(f"  composite {fr.method['windows_s']} s: {gain:.2f} dB, {phase:.2f} deg RMS")
        for window_s in (10.0, 20.0, 40.0, 80.0):
            g, p = _rms(_welch_h1(fdoe["u"], fdoe["z"], fdoe["fs"], window_s, omega), H_true,
                        mask)
            print(f"  scipy csd/welch H1 {window_s:.0f} s: {g:.2f} dB, {p:.2f} deg RMS")
            assert gain < g
            assert phase < phase_margin * p
