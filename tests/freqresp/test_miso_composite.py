"""Composite conditioning (MISOSA per window, then COMPOSITE) against a known two-input system.

y[n] = G1 u1 + G2 u2 + noise at 40 Hz with correlated inputs: u2 = 0.7 G2 u1 + 0.7 w (w an
independent, band-limited "off-axis" pilot input), u1 a piloted-like sweep (exponential
0.3-16 rad/s over 150 s, amplitude modulation, phase wander and band-limited pilot noise).
The truth is the generating relation itself: G1 a delay of exactly 2 samples (0.05 s) times
1.5, or that delay times a discrete second-order mode; G2 the Tustin discretisation of
2 / (s + 2); their frequency responses are evaluated exactly at e^{j omega dt}.
Monte-Carlo runs change only the output noise (the inputs are fixed), so the scatter is the
random error the formula describes.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
from scipy import signal

from fqcheck.freqresp import composite, default_windows, log_grid, spectra
from fqcheck.freqresp.miso import conditioned

FS = 40.0
T_S = 150.0
N = int(T_S * FS)
DELAY_N = 2  # 0.05 s
OMEGA = log_grid(0.3, 16.0)
LAG = signal.bilinear([2.0], [1.0, 2.0], FS)  # G2 = 2 / (s + 2), Tustin
SEEDS = range(8)


def pilot_sweep(rng: np.random.Generator) -> np.ndarray:
    t = np.arange(N) / FS
    k = np.log(16.0 / 0.3) / T_S
    phase = 0.3 * (np.exp(k * t) - 1.0) / k + 0.3 * np.cumsum(rng.standard_normal(N)) / FS
    amp = 1.0 + 0.3 * np.sin(2 * np.pi * t / 37.0 + rng.uniform(0, 2 * np.pi))
    b, a = signal.butter(2, 3.0 / (FS / 2))
    return np.asarray(amp * np.sin(phase) + 0.3 * signal.lfilter(b, a, rng.standard_normal(N)))


def inputs() -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(1)
    u1 = pilot_sweep(rng)
    b, a = signal.butter(2, 2.5 / (FS / 2))
    w = 3.0 * signal.lfilter(b, a, rng.standard_normal(N))
    return u1, 0.7 * signal.lfilter(*LAG, u1) + 0.7 * w


def system(mode: tuple[float, float] | None) -> tuple[Callable, Callable]:
    """(simulate u1 -> G1 u1, G1(omega)); ``mode`` (omega_n, zeta) adds a Tustin mode."""
    if mode is None:
        b, a = np.array([1.5]), np.array([1.0])
    else:
        wn, zeta = mode
        b, a = signal.bilinear([1.5 * wn**2], [1.0, 2 * zeta * wn, wn**2], FS)

    def sim(u: np.ndarray) -> np.ndarray:
        return np.asarray(signal.lfilter(b, a, np.concatenate([np.zeros(DELAY_N), u[:-DELAY_N]])))

    def truth(omega: np.ndarray) -> np.ndarray:
        return signal.freqz(b, a, omega / FS)[1] * np.exp(-1j * omega * DELAY_N / FS)

    return sim, truth


def g2_truth(omega: np.ndarray) -> np.ndarray:
    return signal.freqz(*LAG, omega / FS)[1]


def gain_db(r: np.ndarray) -> np.ndarray:
    return np.abs(20 * np.log10(np.abs(r)))


def phase_deg(r: np.ndarray) -> np.ndarray:
    return np.abs(np.degrees(np.angle(r)))


def test_noise_free_composite_conditioning_recovers_both_paths() -> None:
    u1, u2 = inputs()
    sim, g1 = system(None)
    y = sim(u1) + signal.lfilter(*LAG, u2)
    res = conditioned(u1, u2, y, FS, OMEGA)
    # default windows: the composite's own rule, half the 150 s record down by halving
    assert res.first.method["windows_s"] == pytest.approx(default_windows(T_S, 0.3, 16.0),
                                                          rel=2e-3)
    assert len(list(res.first.method["windows_s"])) == 4  # type: ignore[call-overload]
    w = np.array(res.first.method["weights"])
    np.testing.assert_allclose(w.sum(axis=0), 1.0)
    assert w[0].max() > 0.1 and w[-1].max() > 0.1  # the composite really mixes the windows
    s = (OMEGA >= 0.6) & (OMEGA <= 12.0)
    r1 = res.first.H[s] / g1(OMEGA[s])
    r2 = res.second.H[s] / g2_truth(OMEGA[s])
    print(f"\nG1: {gain_db(r1).max():.3f} dB {phase_deg(r1).max():.3f} deg; "
          f"G2: {gain_db(r2).max():.3f} dB {phase_deg(r2).max():.3f} deg")
    # measured 0.116 dB / 0.50 deg and 0.218 dB / 1.28 deg: window leakage of the memory
    # of G2 (time constant 0.5 s) and the delay, the accuracy class of any windowed estimate
    assert gain_db(r1).max() < 0.15 and phase_deg(r1).max() < 0.6
    assert gain_db(r2).max() < 0.25 and phase_deg(r2).max() < 1.5
    assert res.first.coherence[s].min() > 0.99 and res.multiple_coherence.min() > 0.99
    # the plain H1 of y/u1 is G1 + G2 G_12 / G_11 = G1 + 0.7 G2^2 (w independent of u1)
    plain = composite(u1, y, FS, OMEGA).H[s]
    biased = g1(OMEGA[s]) + 0.7 * g2_truth(OMEGA[s]) ** 2
    print(f"plain H1: max |H1/G1 - 1| {np.abs(plain / g1(OMEGA[s]) - 1).max():.3f}, "
          f"median |H1/(G1 + 0.7 G2^2) - 1| {np.median(np.abs(plain / biased - 1)):.3f}")
    assert np.abs(plain / g1(OMEGA[s]) - 1).max() > 0.3
    assert np.median(np.abs(plain / biased - 1)) < 0.1


def test_one_window_is_the_two_input_least_squares_solution() -> None:
    # independent route: H solves [[G11, G12], [G21, G22]] [H1, H2]^T = [G1y, G2y]^T
    rng = np.random.default_rng(7)
    u1, u2 = inputs()
    sim, _ = system(None)
    y = sim(u1) + signal.lfilter(*LAG, u2) + 0.5 * rng.standard_normal(N)
    res = conditioned(u1, u2, y, FS, OMEGA, 18.8)
    assert res.first.method["windows_s"] == [pytest.approx(18.8, abs=0.03)]
    G = spectra([u1, u2, y], FS, OMEGA, 18.8).G
    A = np.moveaxis(G[:2, :2], -1, 0)  # A[k, i, j] = G_ij(omega_k)
    h = np.linalg.solve(A, G[:2, 2].T[..., None])[..., 0]
    np.testing.assert_allclose(res.first.H, h[:, 0], rtol=1e-9)
    np.testing.assert_allclose(res.second.H, h[:, 1], rtol=1e-9)
    # and it is the list form of the same window
    np.testing.assert_allclose(conditioned(u1, u2, y, FS, OMEGA, [18.8]).first.H, res.first.H)


def monte_carlo(mode: tuple[float, float] | None, noise: float) -> dict:
    """Relative errors H/G1 - 1 and random errors of the composite and each of its windows."""
    u1, u2 = inputs()
    sim, g1 = system(mode)
    y0 = sim(u1) + signal.lfilter(*LAG, u2)
    truth = g1(OMEGA)
    out: dict = {"err": {}, "eps": {}, "coh": []}
    wins: list[float] = []
    for seed in SEEDS:
        y = y0 + noise * np.std(y0) * np.random.default_rng(1000 + seed).standard_normal(N)
        fr = conditioned(u1, u2, y, FS, OMEGA).first
        wins = [float(x) for x in fr.method["windows_s"]]  # type: ignore[attr-defined]
        out["coh"].append(fr.coherence)
        runs = [("composite", fr)] + [(w, conditioned(u1, u2, y, FS, OMEGA, w).first)
                                      for w in wins]
        for key, f in runs:
            out["err"].setdefault(key, []).append(f.H / truth - 1)
            out["eps"].setdefault(key, []).append(f.random_error)
    band = np.mean(out["coh"], axis=0) >= 0.6  # the coherent band (mean partial coherence)
    out["band"] = band
    out["windows"] = wins
    out["rms"] = {k: float(np.sqrt(np.mean(np.abs(np.array(e)[:, band]) ** 2)))
                  for k, e in out["err"].items()}
    return out


@pytest.fixture(scope="module")
def delay_mc() -> dict:
    return monte_carlo(None, 1.0)


def test_noisy_composite_against_its_single_windows_delay(delay_mc: dict) -> None:
    rms = delay_mc["rms"]
    singles = [rms[w] for w in delay_mc["windows"]]
    print("\ndelay: composite", f"{rms['composite']:.4f}", "singles",
          {w: round(rms[w], 4) for w in delay_mc["windows"]})
    # measured: composite 0.106; singles 0.075 (9.4 s), 0.110, 0.154 (37.5 s, the single
    # window used before), 0.318. A pure delay has nothing to resolve, so the shortest
    # window is best everywhere; inverse-variance weights of strongly correlated windows
    # give it about half the weight, so the composite does NOT reach the best here
    # (the single-input composite of G1 u1 + noise: 0.074 vs best 0.056, the same pattern).
    assert delay_mc["band"].sum() >= 45
    assert rms["composite"] < 0.5 * max(singles)
    assert rms["composite"] < rms[delay_mc["windows"][len(singles) // 2]]  # the old default
    assert rms["composite"] < 1.5 * min(singles)


def test_noisy_composite_against_its_single_windows_mode() -> None:
    mc = monte_carlo((1.0, 0.3), 0.5)
    rms = mc["rms"]
    singles = [rms[w] for w in mc["windows"]]
    print("\nmode: composite", f"{rms['composite']:.4f}", "singles",
          {w: round(rms[w], 4) for w in mc["windows"]})
    # a mode at 1 rad/s (zeta 0.3): long windows resolve it, short ones average more.
    # measured: composite 0.191; singles 0.571 (9.4 s), 0.254, 0.197 (37.5 s), 0.218
    assert mc["band"].sum() >= 25
    assert rms["composite"] <= min(singles)
    assert rms["composite"] < 0.4 * max(singles)


def test_random_error_agrees_with_monte_carlo_scatter(delay_mc: dict) -> None:
    band = delay_mc["band"]
    for key in ["composite", *delay_mc["windows"]]:
        e = np.array(delay_mc["err"][key])[:, band]
        eps = np.array(delay_mc["eps"][key])[:, band]
        # eps is the normalised error of |H| and, in rad, of the phase (Bendat & Piersol)
        z_gain = float(np.sqrt(np.mean((np.abs(1 + e) - 1) ** 2 / eps**2)))
        z_phase = float(np.sqrt(np.mean(np.angle(1 + e) ** 2 / eps**2)))
        print(f"{key}: scatter / eps gain {z_gain:.2f}, phase {z_phase:.2f}")
        # measured composite 1.04 / 1.08; windows 0.94-1.14 / 1.01-1.27
        assert 0.6 < z_gain < 1.6 and 0.6 < z_phase < 1.6
