"""The Cramer-Rao bound of LOES parameters against an analytic case.

First-order system G = K / (s + a) (the ``roll_rate`` form, tau fixed at 0), a multisine of
whole periods (no leakage) and white output noise of known sigma: the time-domain Fisher
information is exactly F = N / (2 sigma^2) sum_k A_k^2 Re[conj(dG_k) dG_k^T] with
dG/dK = 1 / (j w + a), dG/da = -K / (j w + a)^2.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import optimize

from fqcheck.errors import FitError
from fqcheck.loes.crb import cramer_rao, fisher_information, record_lines

FS, N, K, A, SIGMA = 50.0, 2000, 2.0, 1.5, 0.3
T = np.arange(N) / FS
BINS = np.arange(3, 200, 13)
W = 2.0 * np.pi * BINS / (N / FS)
AMP = 1.0 + 0.5 * np.cos(BINS)  # unequal amplitudes
PHI = np.random.default_rng(7).uniform(0.0, 2.0 * np.pi, len(BINS))


def output(k: float, a: float) -> np.ndarray:
    G = k / (1j * W + a)
    return np.sum(AMP[:, None] * np.abs(G)[:, None]
                  * np.cos(W[:, None] * T + PHI[:, None] + np.angle(G)[:, None]), axis=0)


U = np.sum(AMP[:, None] * np.cos(W[:, None] * T + PHI[:, None]), axis=0)
VALUES = {"K": K, "inv_T_R": A, "tau": 0.0}


def analytic_bound() -> np.ndarray:
    dK, da = 1.0 / (1j * W + A), -K / (1j * W + A) ** 2
    F = N / (2.0 * SIGMA**2) * np.array([
        [np.sum(AMP**2 * np.abs(dK) ** 2), np.sum(AMP**2 * np.real(np.conj(dK) * da))],
        [np.sum(AMP**2 * np.real(np.conj(dK) * da)), np.sum(AMP**2 * np.abs(da) ** 2)]])
    return np.asarray(np.sqrt(np.diag(np.linalg.inv(F))))


def white(omega: np.ndarray) -> np.ndarray:
    return np.full(len(omega), SIGMA**2)


def test_bound_equals_the_analytic_fisher_information():
    lines = record_lines(U, FS, (0.01, 100.0))
    crb = cramer_rao("roll_rate", VALUES, ["K", "inv_T_R"], lines, white)
    sd = analytic_bound()
    assert crb["K"] == pytest.approx(sd[0], rel=1e-9)
    assert crb["inv_T_R"] == pytest.approx(sd[1], rel=1e-9)


def test_bound_is_reached_by_the_maximum_likelihood_estimate():
    """The time-domain least-squares estimate (ML for white Gaussian noise) over 300 noise
    realisations scatters as the bound says (within the 8 % sampling error of a sd)."""
    crb = cramer_rao("roll_rate", VALUES, ["K", "inv_T_R"], record_lines(U, FS, (0.01, 100.0)),
                     white)
    y0 = output(K, A)
    est = []
    for s in range(300):
        y = y0 + SIGMA * np.random.default_rng(100 + s).standard_normal(N)
        est.append(optimize.least_squares(lambda x, y=y: y - output(*x), [K, A]).x)
    sd = np.std(est, axis=0, ddof=1)
    assert sd[0] == pytest.approx(crb["K"], rel=0.12)
    assert sd[1] == pytest.approx(crb["inv_T_R"], rel=0.12)


def test_information_adds_over_segments_and_scales_with_noise():
    one = record_lines(U, FS, (0.01, 100.0))
    F1 = fisher_information("roll_rate", VALUES, ["K", "inv_T_R"], one, white)
    F2 = fisher_information("roll_rate", VALUES, ["K", "inv_T_R"], one + one, white)
    F4 = fisher_information("roll_rate", VALUES, ["K", "inv_T_R"], one,
                            lambda w: 4.0 * white(w))
    np.testing.assert_allclose(F2, 2.0 * F1, rtol=1e-12)
    np.testing.assert_allclose(F4, F1 / 4.0, rtol=1e-12)
    # a band that holds no line gives no information about anything
    none = record_lines(U, FS, (1e-3, 2e-3))
    assert np.all(fisher_information("roll_rate", VALUES, ["K"], none, white) == 0.0)


def test_delay_bound_of_a_pure_delay():
    """tau alone: F = 2 sum_k w_k^2 |G|^2 |U_k|^2 / (N sigma^2), |G| = K."""
    lines = record_lines(U, FS, (0.01, 100.0))
    crb = cramer_rao("roll_rate", {"K": K, "inv_T_R": A, "tau": 0.05}, ["tau"], lines, white)
    G2 = K**2 / (W**2 + A**2)
    F = N / (2.0 * SIGMA**2) * np.sum(AMP**2 * W**2 * G2)
    assert crb["tau"] == pytest.approx(1.0 / np.sqrt(F), rel=1e-9)


def test_unknown_parameter_is_a_fit_error():
    with pytest.raises(FitError, match="omega_sp"):
        cramer_rao("roll_rate", VALUES, ["omega_sp"], record_lines(U, FS, (0.1, 10.0)), white)
