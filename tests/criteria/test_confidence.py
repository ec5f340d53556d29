"""The one statistics rule on small analytic cases: known differences with known random
errors at, inside and outside a boundary, and its error rates by Monte Carlo."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from fqcheck.criteria.bands import (
    effective_averages,
    frf_band,
    normal_band,
    ratio_band,
    relative_radius,
)
from fqcheck.criteria.confidence import (
    FAIL,
    INCONCLUSIVE,
    PASS,
    combine,
    interval_claims,
    level_region_claim,
    more_data_factor,
    region_radius,
    sidak_multiplier,
)
from fqcheck.criteria.envelope import envelope_claim

W = np.geomspace(0.3, 10.0, 40)
FLAT = (np.full(40, 1.0), np.full(40, -1.0), np.full(40, 10.0), np.full(40, -10.0))


def claim(gain, gain_sigma, phase=None, phase_sigma=None, **kw):
    """The envelope claim of a difference with normal errors, the Sidak band x +/- c sigma
    over the 80 gain and phase intervals."""
    g = np.broadcast_to(np.asarray(gain, float), W.shape)
    p = np.zeros(40) if phase is None else np.broadcast_to(np.asarray(phase, float), W.shape)
    gs = np.broadcast_to(np.asarray(gain_sigma, float), W.shape)
    ps = np.full(40, 0.1) if phase_sigma is None else np.broadcast_to(
        np.asarray(phase_sigma, float), W.shape)
    band = normal_band(g, gs, ps, sidak_multiplier(0.95, 80))
    return envelope_claim(W, g, p, band, FLAT, required_band=(0.3, 10.0),
                          confidence=kw.pop("confidence", 0.95), **kw)


def test_sidak_multiplier_closed_form():
    assert sidak_multiplier(0.95, 1) == pytest.approx(stats.norm.isf(0.025), rel=1e-12)
    a = 1 - 0.95 ** (1 / 80)
    assert sidak_multiplier(0.95, 80) == pytest.approx(stats.norm.isf(a / 2), rel=1e-12)
    assert region_radius(0.95, 1) == pytest.approx(1.959964, rel=1e-6)
    assert region_radius(0.95, 2) == pytest.approx(math.sqrt(5.991465), rel=1e-6)
    with pytest.raises(ValueError, match="confidence"):
        sidak_multiplier(1.0, 3)


def test_inside_outside_and_straddling_the_envelope():
    c = sidak_multiplier(0.95, 80)  # 40 gain + 40 phase intervals
    # inside: 0.5 + c * 0.1 = 0.83 < 1
    assert claim(0.5, 0.1).outcome == PASS
    # the band's far edge just reaches past the envelope: 0.5 + c * 0.16 > 1
    straddle = claim(0.5, 0.16)
    assert straddle.outcome == INCONCLUSIVE
    assert straddle.factor == pytest.approx((c * 0.16 / 0.5) ** 2, rel=1e-9)
    assert "record length" in straddle.resolve()
    # outside on the estimate but within its error: inconclusive, and says the estimate is out
    out_est = claim(1.1, 0.1)
    assert out_est.outcome == INCONCLUSIVE and "estimate itself lies outside" in out_est.resolve()
    # wholly outside: 1.5 - c * 0.1 = 1.17 > 1
    assert claim(1.5, 0.1).outcome == FAIL
    # a single point wholly outside is enough
    g = np.zeros(40)
    g[17] = 2.0
    one = claim(g, 0.05)
    assert one.outcome == FAIL and list(one.outside) == ["upper gain"]
    assert one.outside["upper gain"] == [(W[17], W[17])]


def test_at_the_envelope_exactly():
    # on the envelope with zero error: inside (boundaries are inclusive); any error: straddles
    assert claim(1.0, 0.0).outcome == PASS
    assert claim(1.0, 1e-6).outcome == INCONCLUSIVE


def test_missing_coherent_data_in_the_required_band_withholds_the_pass():
    keep = np.ones(40, bool)
    keep[5:8] = False
    c = envelope_claim(W[keep], np.zeros(37), np.zeros(37),
                       normal_band(np.zeros(37), np.full(37, 0.01), np.full(37, 0.1), 3.0),
                       tuple(e[keep] for e in FLAT),
                       required_band=(0.3, 10.0), grid_omega=W, confidence=0.95)
    assert c.outcome == INCONCLUSIVE
    assert c.uncovered == [(W[5], W[7])]
    assert "no coherent data" in c.sentence() and "coherent data" in c.resolve()
    # a required band beyond the data's grid is uncovered too
    c2 = envelope_claim(W, np.zeros(40), np.zeros(40),
                        normal_band(np.zeros(40), np.full(40, 0.01), np.full(40, 0.1), 3.0),
                        FLAT, required_band=(0.1, 10.0), confidence=0.95)
    assert c2.outcome == INCONCLUSIVE and c2.uncovered[0][0] == 0.1


def test_an_unknown_random_error_can_show_nothing():
    assert claim(0.1, np.nan).outcome == INCONCLUSIVE


def test_error_rates_by_monte_carlo():
    """A true difference just outside the envelope at one frequency passes in at most
    alpha of the runs; a true difference of zero fails in at most alpha of them."""
    rng = np.random.default_rng(11)
    sigma = 0.2
    truth = np.zeros(40)
    truth[20] = 1.02  # just outside the upper gain envelope
    runs = 2000
    passes = fails = 0
    for _ in range(runs):
        g = truth + sigma * rng.standard_normal(40)
        p = 0.5 * rng.standard_normal(40)
        out = claim(g, sigma, p, 0.5).outcome
        passes += out == PASS
        z = sigma * rng.standard_normal(40)
        fails += claim(z, sigma, p, 0.5).outcome == FAIL
    assert passes / runs <= 0.05
    assert fails / runs <= 0.05
    # and power where the data are good enough: zero truth, sigma 0.05, passes always
    zs = [claim(0.05 * rng.standard_normal(40), 0.05).outcome for _ in range(200)]
    assert zs.count(PASS) == 200


def test_two_one_sided_tests_on_a_tolerance():
    c = sidak_multiplier(0.95, 2)
    got = interval_claims(["a", "b"], [0.01, 0.09], [0.01, 0.01], [0.1, 0.1], 0.95)
    assert got[0].outcome == PASS  # 0.01 + c 0.01 < 0.1
    assert got[1].outcome == INCONCLUSIVE  # 0.09 + c 0.01 > 0.1 > 0.09 - c 0.01
    assert got[1].factor() == pytest.approx((c * 0.01 / 0.01) ** 2)
    far = interval_claims(["a"], [-0.2], [0.02], [0.1], 0.95)[0]
    assert far.outcome == FAIL and far.low < -0.2 < far.high
    assert interval_claims(["a"], [0.0], [math.nan], [0.1], 0.95)[0].outcome == INCONCLUSIVE


def test_level_over_a_one_dimensional_region():
    # Level 1 when x >= 0.8, Level 2 when x >= 0.5, else Level 3
    def level(x):
        return 1 if x[0] >= 0.8 else 2 if x[0] >= 0.5 else 3

    sure = level_region_claim(level, np.array([1.0]), np.array([[0.01]]), 1, 0.95)
    assert (sure.best, sure.worst, sure.outcome) == (1, 1, PASS)  # 1 - 1.96 * 0.1 > 0.8
    near = level_region_claim(level, np.array([0.85]), np.array([[0.01]]), 1, 0.95)
    assert (near.best, near.worst, near.outcome) == (1, 2, INCONCLUSIVE)
    far = level_region_claim(level, np.array([0.4]), np.array([[0.0001]]), 1, 0.95)
    assert (far.best, far.worst, far.outcome) == (3, 3, FAIL)


def test_level_over_a_correlated_ellipse():
    """Level 1 inside the box |x| <= 1, |y| <= 1. With sigma 0.3 and a correlation of
    0.9 the ellipse (radius 2.448) reaches x + y = 2 * 0.3 * 2.448 sqrt(1.9 / 2) = 1.43 along
    its long axis: past the corner region, so not a pass; uncorrelated with sigma 0.3 its
    extent on each axis is 0.734: a pass."""
    def level(p):
        return 1 if abs(p[0]) <= 1 and abs(p[1]) <= 1 else 2

    s = 0.3
    indep = level_region_claim(level, np.zeros(2), np.diag([s * s, s * s]), 1, 0.95)
    assert indep.outcome == PASS
    rho = 0.9
    cov = s * s * np.array([[1, rho], [rho, 1]])
    corr = level_region_claim(level, np.array([0.4, 0.4]), cov, 1, 0.95)
    # along (1, 1)/sqrt(2) the semi-axis is s sqrt(1 + rho) r = 0.3 * 1.378 * 2.448 = 1.01,
    # so x = 0.4 + 1.01 / sqrt(2) = 1.11 > 1: the region leaves Level 1
    assert corr.outcome == INCONCLUSIVE and corr.worst == 2


def test_more_data_factor_and_combine():
    assert more_data_factor(0.2, 2.0, 0.2) == pytest.approx(4.0)
    assert math.isinf(more_data_factor(0.2, 2.0, -0.1))
    assert combine([PASS, PASS]) == PASS
    assert combine([PASS, INCONCLUSIVE]) == INCONCLUSIVE
    assert combine([INCONCLUSIVE, FAIL, PASS]) == FAIL
    assert combine([]) == INCONCLUSIVE


def test_confidence_circle_large_sample_limit_and_edges():
    eps = np.array([0.01, 0.05])
    coh = np.array([0.99, 0.9])
    n = effective_averages(coh, eps)
    np.testing.assert_allclose(n, (1 - coh) / (2 * coh * eps**2))
    big = relative_radius(np.full(2, 0.999), np.full(2, 1e-4), 0.05)  # n_d = 50 000
    np.testing.assert_allclose(big, 1e-4 * math.sqrt(-2 * math.log(0.05)), rtol=1e-3)
    exact = relative_radius(np.ones(3), np.zeros(3), 0.01)
    assert np.all(exact == 0.0)
    hopeless = relative_radius(np.array([0.0, 0.5, 0.9]), np.array([np.inf, np.nan, 0.9]), 0.05)
    assert np.all(np.isinf(hopeless[:2])) and math.isinf(hopeless[2])  # n_d < 1: nothing
    b = ratio_band(np.zeros(1), np.array([0.1]), np.array([0.2]))
    assert b.gain_low_db[0] == pytest.approx(20 * math.log10(0.8 / 1.1))
    assert b.gain_high_db[0] == pytest.approx(20 * math.log10(1.2 / 0.9))
    assert b.phase_half_deg[0] == pytest.approx(math.degrees(math.asin(0.1) + math.asin(0.2)))


@pytest.mark.parametrize("n_d", [3, 8, 30])
def test_confidence_circle_covers_the_true_response(n_d):
    """H1 from n_d windows of Gaussian input and output noise (the model behind Bendat &
    Piersol Eq. 9.90): the circle from the estimate's own coherence and random error covers
    the true H in at least 95 % of the runs, also for few averages, where a normal band
    of the same nominal level does not."""
    rng = np.random.default_rng(n_d)
    H, runs = 1.5 * np.exp(-0.7j), 4000
    x = (rng.standard_normal((runs, n_d)) + 1j * rng.standard_normal((runs, n_d))) / math.sqrt(2)
    noise = 0.6 * (rng.standard_normal((runs, n_d)) + 1j * rng.standard_normal((runs, n_d)))
    y = H * x + noise / math.sqrt(2)
    gxx = np.sum(np.abs(x) ** 2, axis=1)
    gyy = np.sum(np.abs(y) ** 2, axis=1)
    gxy = np.sum(np.conj(x) * y, axis=1)
    h = gxy / gxx
    coh = np.abs(gxy) ** 2 / (gxx * gyy)
    eps = np.sqrt(1 - coh) / (np.sqrt(coh) * np.sqrt(2 * n_d))
    rho = relative_radius(coh, eps, 0.05)
    covered = np.abs(h - H) <= rho * np.abs(h)
    assert covered.mean() >= 0.95 - 3 * math.sqrt(0.05 * 0.95 / runs)
    if n_d == 3:
        normal = np.abs(h - H) <= eps * math.sqrt(-2 * math.log(0.05)) * np.abs(h)
        assert normal.mean() < 0.93  # the heavy tails the F quantile carries


def test_a_ratio_band_of_two_measured_responses_counts_both_sides():
    coh, eps = np.full(10, 0.95), np.full(10, 0.02)
    both = frf_band(coh, eps, coh, eps, np.zeros(10), 0.95)
    one = frf_band(np.ones(10), np.zeros(10), coh, eps, np.zeros(10), 0.95)
    assert np.all(both.gain_high_db > one.gain_high_db)  # two circles, each at alpha / 20
    assert np.all(one.gain_low_db < 0) and np.all(one.phase_half_deg > 0)
