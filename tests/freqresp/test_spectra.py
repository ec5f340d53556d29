"""Spectra on an arbitrary grid: exact transforms, Welch scaling, window placement."""

from __future__ import annotations

import importlib

import numpy as np
import pytest
from freqresp_signals import random_input
from scipy import signal

from fqcheck.errors import DataError
from fqcheck.freqresp.spectra import (
    band_correlation_factor,
    dft,
    effective_windows,
    spectra,
    taper_window,
    window_starts,
)


def test_direct_dft_and_czt_on_fft_bins_equal_numpy_fft() -> None:
    rng = np.random.default_rng(0)
    x = rng.standard_normal((3, 256))
    dt = 0.02
    bins = 2 * np.pi * np.fft.fftfreq(256, dt)[:128]  # uniform: chirp-z path
    ref = np.fft.fft(x, axis=-1)[:, :128]
    np.testing.assert_allclose(dft(x, dt, bins), ref, rtol=0, atol=1e-10 * np.abs(ref).max())
    uneven = bins[[0, 1, 2, 5, 17, 40, 127]]  # non-uniform: direct DFT path
    np.testing.assert_allclose(
        dft(x, dt, uneven), ref[:, [0, 1, 2, 5, 17, 40, 127]], atol=1e-10 * np.abs(ref).max()
    )


def test_dft_between_bins_is_the_exact_transform_of_a_sine() -> None:
    # x = cos(w0 t) on N samples: X(w0) = sum cos(w0 t) exp(-j w0 t) -> N/2 (plus a tiny term)
    fs, n, w0 = 50.0, 5000, 3.3333
    t = np.arange(n) / fs
    X = dft(np.cos(w0 * t), 1 / fs, np.array([1.0, w0]))
    expected = 0.5 * n + 0.5 * np.sum(np.exp(-2j * w0 * t))
    assert X[1] == pytest.approx(expected, rel=1e-10)


def test_density_matches_scipy_welch_per_rad_s() -> None:
    fs, n_win, step = 40.0, 400, 80
    n = n_win + 12 * step  # windows land where scipy puts them
    x = random_input(n, fs, 5.0, 1)
    y = np.roll(x, 3) + 0.1 * random_input(n, fs, 8.0, 2)
    w = taper_window(n_win, "hann")
    f, pxx = signal.welch(x, fs, window=w, nperseg=n_win, noverlap=n_win - step)
    _, pxy = signal.csd(x, y, fs, window=w, nperseg=n_win, noverlap=n_win - step)
    omega = 2 * np.pi * f[1:60]
    sp = spectra([x, y], fs, omega, n_win / fs, 0.8, band_average=False)
    np.testing.assert_allclose(sp.G[0, 0].real, pxx[1:60] / (2 * np.pi), rtol=1e-10)
    np.testing.assert_allclose(sp.G[0, 1], pxy[1:60] / (2 * np.pi), rtol=1e-10)


def test_windows_stay_inside_segments_and_cover_them() -> None:
    segs = [(0, 1000), (1000, 1700), (1700, 1750)]
    starts = window_starts(segs, 250, 0.8)
    for s in starts:
        assert any(a <= s and s + 250 <= b for a, b in segs)
    assert min(starts) == 0 and 1000 - 250 in starts and 1700 - 250 in starts
    assert not any(s >= 1700 for s in starts)  # the 50-sample segment gives no window


def test_join_of_segments_is_not_straddled() -> None:
    # Two unrelated sweeps, each y = 2 u(t - 0.1 s) computed inside its own segment.
    fs, n = 50.0, 3000
    u1, u2 = random_input(n, fs, 5, 3), 5 * random_input(n, fs, 5, 4)
    y1, y2 = (2 * np.concatenate([np.zeros(5), u[:-5]]) for u in (u1, u2))
    u, y = np.concatenate([u1, u2]), np.concatenate([y1, y2])
    y[n : n + 5] = 2 * u1[-5:]  # the join: what a straddling window would see
    omega = np.linspace(1, 10, 10)
    seg = spectra([u, y], fs, omega, 20.0, segments=[(0, n), (n, 2 * n)])
    H = seg.G[0, 1] / seg.G[0, 0].real
    np.testing.assert_allclose(H, 2 * np.exp(-0.1j * omega), rtol=0.02)


def test_effective_number_of_windows_welch_1967() -> None:
    w = taper_window(1000, "hann")
    assert effective_windows(w, [0, 1000, 2000]) == pytest.approx(3.0)
    # 50 % Hann overlap: rho = 1/6 exactly (Welch 1967): K_eff -> K / (1 + 2/36)
    k = 200
    keff = effective_windows(w, [500 * i for i in range(k)])
    assert keff == pytest.approx(k * k / (k + 2 * (k - 1) * (1 / 6) ** 2), rel=2e-3)


def test_band_correlation_of_hann_neighbours() -> None:
    # adjacent Hann frequencies: |rho| = 2/3, next 1/6 -> m^2 / (m + 2(m-1) 4/9 + 2(m-2)/36)
    w = taper_window(2000, "hann")
    assert band_correlation_factor(w, 1) == 1.0
    assert band_correlation_factor(w, 3) == pytest.approx(9 / (3 + 4 * 4 / 9 + 2 / 36), rel=1e-3)


def test_bad_arguments_raise_data_errors_naming_the_key() -> None:
    x = np.zeros(100)
    with pytest.raises(DataError, match="longer than the longest segment") as e:
        spectra([x, x], 10.0, np.array([1.0]), 20.0)
    assert e.value.key == "window_s"
    with pytest.raises(DataError) as e:
        spectra([x, x], 10.0, np.array([2.0, 1.0]), 5.0)
    assert e.value.key == "omega"
    with pytest.raises(DataError) as e:
        spectra([x, x], 10.0, np.array([1.0]), 5.0, overlap=1.0)
    assert e.value.key == "overlap"


def test_the_exact_sum_off_the_bins_matches_the_definition(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # many windows, log-spaced (non-uniform) frequencies well between the FFT bins;
    # 3001 samples is not a multiple of the factorisation's block, and complex rows too
    rng = np.random.default_rng(7)
    x = rng.standard_normal((2, 5, 3001))
    dt = 0.02
    omega = np.geomspace(0.05, 150.0, 97)
    t = np.arange(3001) * dt
    kernel = np.exp(-1j * np.outer(t, omega))
    ref = x @ kernel  # the definition, term by term
    scale = np.abs(ref).max()
    np.testing.assert_allclose(dft(x, dt, omega), ref, atol=1e-11 * scale)
    z = x[0] + 1j * x[1]
    np.testing.assert_allclose(dft(z, dt, omega), z @ kernel, atol=1e-11 * scale)
    # the same when the rows are processed a few at a time
    module = importlib.import_module("fqcheck.freqresp.spectra")  # the name is the function
    monkeypatch.setattr(module, "_BLOCK_BYTES", 200_000)
    np.testing.assert_allclose(dft(x, dt, omega), ref, atol=1e-11 * scale)
