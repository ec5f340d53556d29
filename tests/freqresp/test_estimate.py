"""Single-window H1: exact cases, known systems, random error against Monte Carlo."""

from __future__ import annotations

import numpy as np
import pytest
from freqresp_signals import random_input, sweep

from fqcheck.data.models import TransferFunctionModel
from fqcheck.freqresp import composite, estimate, log_grid, phase_error_deg

FS = 50.0


def test_static_gain_is_exact_with_unit_coherence() -> None:
    u = random_input(6000, FS, 8.0, 10)
    omega = log_grid(0.3, 30.0)
    fr = estimate(u, -3.7 * u, FS, omega, 20.0)
    np.testing.assert_allclose(fr.H, -3.7, rtol=0, atol=1e-10)
    np.testing.assert_allclose(fr.coherence, 1.0, atol=1e-10)
    np.testing.assert_allclose(fr.random_error, 0.0, atol=1e-4)


def test_pure_delay_gives_the_phase_slope() -> None:
    tau = 0.1  # 5 samples
    u = random_input(15000, FS, 10.0, 11)
    y = np.concatenate([np.zeros(5), u[:-5]])
    omega = log_grid(0.5, 20.0)
    fr = estimate(u, y, FS, omega, 20.0)
    phase = np.unwrap(np.angle(fr.H))
    slope = np.polyfit(omega, phase, 1)[0]
    assert -slope == pytest.approx(tau, abs=2e-4)
    # pointwise: within 3 sigma of the random error (plus the window's own delay leakage)
    sigma = np.radians(phase_error_deg(fr))
    assert np.all(np.abs(phase + omega * tau) <= 3 * sigma + 1e-3)
    np.testing.assert_allclose(np.abs(fr.H), 1.0, atol=0.01)


@pytest.mark.parametrize(
    ("model", "input_kind", "gain_tol_db", "phase_tol_deg"),
    [
        (TransferFunctionModel((2.0,), (0.5, 1.0)), "random", 0.2, 1.5),
        (TransferFunctionModel((9.0,), (1.0, 1.2, 9.0)), "sweep", 0.6, 3.0),
    ],
)
def test_known_systems_are_recovered(
    model: TransferFunctionModel, input_kind: str, gain_tol_db: float, phase_tol_deg: float
) -> None:
    n = 12000
    t = np.arange(n) / FS
    u = random_input(n, FS, 8.0, 12) if input_kind == "random" else sweep(n / FS, FS, 0.3, 15)
    y = model.simulate(t, u)
    y = y + 0.05 * np.std(y) * np.random.default_rng(13).standard_normal(n)
    omega = log_grid(0.5, 12.0)
    fr = composite(u, y, FS, omega, [10.0, 20.0, 40.0, 80.0])
    ratio = fr.H / model.evaluate(omega)
    gain_err = 20 * np.log10(np.abs(ratio))
    phase_err = np.degrees(np.angle(ratio))
    print(
        f"\n{input_kind}: max gain error {np.abs(gain_err).max():.3f} dB, "
        f"max phase error {np.abs(phase_err).max():.3f} deg"
    )
    assert np.abs(gain_err).max() < gain_tol_db
    assert np.abs(phase_err).max() < phase_tol_deg


def test_random_error_matches_monte_carlo_scatter() -> None:
    # Noise well above the window's leakage (leakage lowers the coherence without adding
    # scatter to H1, so eps_r over-predicts where a window holds few periods).
    model = TransferFunctionModel((4.0,), (1.0, 2.0, 4.0))
    n = 12000
    t = np.arange(n) / FS
    omega = np.array([2.5, 4.0, 6.0, 9.0])
    H0 = model.evaluate(omega)
    rel: dict[str, list[np.ndarray]] = {"single": [], "composite": []}
    pred: dict[str, list[np.ndarray]] = {"single": [], "composite": []}
    for k in range(30):
        u = random_input(n, FS, 5.0, 100 + k)
        y = model.simulate(t, u)
        y = y + np.std(y) * random_input(n, FS, 10.0, 1000 + k) / 0.6
        for which, fr in (
            ("single", estimate(u, y, FS, omega, 20.0)),
            ("composite", composite(u, y, FS, omega, [10.0, 20.0, 40.0])),
        ):
            rel[which].append(np.abs(fr.H) / np.abs(H0) - 1.0)
            pred[which].append(fr.random_error)
    for which in rel:
        scatter = np.std(np.array(rel[which]), axis=0)
        predicted = np.mean(np.array(pred[which]), axis=0)
        print(
            f"\n{which}: scatter {np.round(scatter, 4)}, predicted eps_r {np.round(predicted, 4)}"
        )
        assert np.all(predicted / scatter < 1.5)
        assert np.all(predicted / scatter > 1 / 1.5)
