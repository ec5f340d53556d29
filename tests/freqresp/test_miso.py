"""Two correlated inputs: conditioned responses recover both paths where H1 is biased."""

from __future__ import annotations

import numpy as np
from freqresp_signals import random_input

from fqcheck.data.models import TransferFunctionModel
from fqcheck.freqresp import conditioned, estimate, log_grid

FS = 50.0


def test_conditioning_recovers_both_paths() -> None:
    n = 15000
    t = np.arange(n) / FS
    u1 = random_input(n, FS, 5.0, 31)
    u2 = 0.8 * u1 + 0.6 * random_input(n, FS, 5.0, 32)  # strongly correlated inputs
    G1 = TransferFunctionModel((2.0,), (1.0, 2.0))
    G2 = TransferFunctionModel((-1.0, -2.0), (1.0, 1.5, 6.0))
    y = G1.simulate(t, u1) + G2.simulate(t, u2)
    y = y + 0.05 * np.std(y) * np.random.default_rng(33).standard_normal(n)
    omega = log_grid(1.0, 10.0)
    res = conditioned(u1, u2, y, FS, omega, 40.0)
    for fr, model in ((res.first, G1), (res.second, G2)):
        ratio = fr.H / model.evaluate(omega)
        gain_db = 20 * np.log10(np.abs(ratio))
        phase_deg = np.degrees(np.angle(ratio))
        print(f"\n{fr.name}: max {np.abs(gain_db).max():.2f} dB, {np.abs(phase_deg).max():.2f} deg")
        # within 4 sigma of its own random error (plus 1 % / 0.5 deg for leakage)
        assert np.all(np.abs(np.abs(ratio) - 1) <= 4 * fr.random_error + 0.01)
        assert np.all(np.abs(np.radians(phase_deg)) <= 4 * fr.random_error + np.radians(0.5))
        assert np.abs(gain_db).max() < 1.0 and np.abs(phase_deg).max() < 5.0
    assert np.all(res.multiple_coherence > 0.95)
    assert np.all(res.input_correlation > 0.35)  # 0.64 in expectation
    single = estimate(u1, y, FS, omega, 20.0)
    biased = np.abs(20 * np.log10(np.abs(single.H / G1.evaluate(omega))))
    assert biased.max() > 2.0  # the single-input H1 of y/u1 carries part of the u2 path
