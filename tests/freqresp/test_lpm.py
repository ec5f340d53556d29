"""Local Polynomial Method: exact recovery with transients, noise variance, coherence, errors."""

from __future__ import annotations

import numpy as np
import pytest
from freqresp_signals import random_input, sweep
from scipy import signal

from fqcheck.data.models import TransferFunctionModel
from fqcheck.errors import DataError
from fqcheck.freqresp import composite, log_grid, lpm


def test_noise_free_sweeps_with_transients_are_recovered_without_leakage() -> None:
    # two sweeps, each starting from a non-zero state and cut while still ringing:
    # leakage that the transient term of every segment must absorb
    fs = 50.0
    model = TransferFunctionModel((2.0, 1.4), (1.0, 1.8, 2.25), 0.0)
    b, a = signal.bilinear(model.num, model.den, fs)
    segs, us, ys = [], [], []
    for k, (lo, hi) in enumerate(((0.2, 12.0), (0.3, 10.0))):
        u = 1.0 + sweep(80.0, fs, lo, hi)  # a trim offset as well
        zi = signal.lfilter_zi(b, a) * (3.0 - 2 * k)  # not the steady state of u[0]
        ys.append(signal.lfilter(b, a, u, zi=zi)[0])
        us.append(u)
        start = sum(len(x) for x in us[:-1])
        segs.append((start, start + len(u)))
    u, y = np.concatenate(us), np.concatenate(ys)
    omega = log_grid(0.5, 8.0)
    w = omega * (1.0 / fs)
    truth = signal.freqz(b, a, worN=w)[1]  # the discrete system the data came from
    fr = lpm(u, y, fs, omega, segments=segs)
    err = np.abs(fr.H / truth - 1.0)
    # the quadratic local model over +-3 lines (0.24 rad/s) is the limit at the low end
    assert np.max(err[omega < 1.0]) < 1e-2
    assert np.max(err[omega >= 1.0]) < 1e-3
    assert np.all(fr.coherence > 0.999)
    h1 = composite(u, y, fs, omega, segments=segs)
    h1_err = np.abs(h1.H / truth - 1.0)
    assert np.max(h1_err[omega >= 1.0]) > 10 * np.max(err[omega >= 1.0])  # H1 leaks


def test_noise_variance_coherence_and_random_error_match_monte_carlo() -> None:
    # white-ish input, white output noise: true coherence |G|^2 S_uu / (|G|^2 S_uu + S_vv)
    fs, n, runs = 20.0, 2400, 60
    model = TransferFunctionModel((1.0,), (1.0, 1.0), 0.0)
    b, a = signal.bilinear(model.num, model.den, fs)
    omega = np.array([0.5, 1.0, 2.0, 4.0])
    truth = signal.freqz(b, a, worN=omega / fs)[1]
    rng = np.random.default_rng(11)
    sigma_v = 0.5
    H, g2, eps = [], [], []
    for _ in range(runs):
        u = rng.standard_normal(n)
        y = signal.lfilter(b, a, u) + sigma_v * rng.standard_normal(n)
        fr = lpm(u, y, fs, omega)
        H.append(fr.H)
        g2.append(fr.coherence)
        eps.append(fr.random_error)
    H, g2, eps = np.array(H), np.array(g2), np.array(eps)
    true_g2 = np.abs(truth) ** 2 / (np.abs(truth) ** 2 + sigma_v**2)
    np.testing.assert_allclose(np.mean(g2, axis=0), true_g2, rtol=0.15)
    scatter = np.std(np.abs(H), axis=0) / np.abs(truth)
    # unbiased: the mean is within 3 standard errors of the truth
    assert np.all(np.abs(np.mean(H, axis=0) - truth) < 3 * np.std(H, axis=0) / np.sqrt(runs))
    ratio = np.median(eps, axis=0) / scatter
    assert np.all((ratio > 0.67) & (ratio < 1.5)), ratio


def test_bad_arguments_name_the_key() -> None:
    u = random_input(1000, 20.0, 4.0, 1)
    with pytest.raises(DataError) as e:
        lpm(u, u, 20.0, np.array([1.0]), order=-1)
    assert e.value.key == "order"
    with pytest.raises(DataError) as e:
        lpm(u, u, 20.0, np.array([2.0, 1.0]))
    assert e.value.key == "omega"
    with pytest.raises(DataError) as e:
        lpm(u, u, 20.0, np.array([1.0]), segments=[(0, 5000)])
    assert e.value.key == "segments"
