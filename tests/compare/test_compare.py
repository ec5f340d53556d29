"""compare: ratios, envelope claims, tolerances, criteria side by side, against analytic
answers; every claim pass / fail / inconclusive at the stated confidence."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import freqresp
from fqcheck.compare import Side, Tolerances, compare, criteria_differences, response_ratio
from fqcheck.criteria.bands import normal_band
from fqcheck.criteria.confidence import sidak_multiplier
from fqcheck.criteria.envelope import envelope_claim
from fqcheck.criteria.muad import muad_envelopes
from fqcheck.criteria.verdict import Verdict
from fqcheck.data import TransferFunctionModel
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.result import CostConvention, FitResult, ParamResult

ROOT = Path(__file__).resolve().parents[2]
W = freqresp.log_grid(0.1, 10.0, 61)


def _fr(name, num, den, delay=0.0, eps=0.0, coherence=None, n_d=20.0):
    """A model's response carrying the random error eps of an estimate from n_d averages
    (its coherence then follows: eps^2 = (1 - g2) / (2 n_d g2)), or a given coherence."""
    fr = freqresp.model_response(TransferFunctionModel(num, den, delay), W, name=name)
    if eps or coherence is not None:
        coh = np.full(W.size, 1.0 / (1.0 + 2 * n_d * eps**2)) if coherence is None else coherence
        fr = FrequencyResponse(fr.name, fr.input, fr.output, fr.omega, fr.H, coh,
                               np.full(W.size, eps))
    return fr


def test_ratio_is_the_analytic_quotient():
    a = _fr("a", [1.0], [1.0, 1.4, 1.0])
    b = _fr("b", [1.0], [1.0, 1.4, 1.0], delay=0.05)
    r = response_ratio(a, b)
    np.testing.assert_allclose(r.gain_db, 0.0, atol=1e-9)
    np.testing.assert_allclose(r.phase_deg, -np.degrees(0.05 * W), atol=1e-9)


def test_ratio_random_error_combines_both_sides():
    a = _fr("a", [1.0], [1.0, 1.0], eps=0.03)
    b = _fr("b", [1.0], [1.0, 1.0], eps=0.04)
    r = response_ratio(a, b)
    # sigma_G = 20/ln10 * hypot(0.03, 0.04) dB = 8.686 * 0.05
    np.testing.assert_allclose(r.gain_sigma_db, 20 / math.log(10) * 0.05, rtol=1e-12)
    np.testing.assert_allclose(r.phase_sigma_deg,
                               math.hypot(math.degrees(math.asin(0.03)),
                                          math.degrees(math.asin(0.04))), rtol=1e-12)


def _muad_claim(w, gain, phase, gs=None, ps=None):
    band = normal_band(gain, gs, ps, sidak_multiplier(0.95, 2 * len(w)))
    return envelope_claim(w, gain, phase, band, muad_envelopes(w),
                          required_band=(w[0], w[-1]), confidence=0.95)


def test_tifs_lead_exceeds_upper_gain_where_the_generator_says():
    """The TIFS following error (a known lead-lag, examples/tifs_glt/truth.yaml) leaves the
    MUAD upper gain envelope over the band the generator computed independently."""
    rec = yaml.safe_load((ROOT / "examples/tifs_glt/truth.yaml").read_text())
    tf = rec["records"]["glt_sweeps"]["transfer_functions"]["q_tifs/q_model (model computer)"]
    lo_t, hi_t = rec["records"]["glt_sweeps"]["model_following"]["above_muad_upper_gain_rad_s"]
    w = freqresp.log_grid(0.1, 10.0, 301)
    H = TransferFunctionModel(tf["num"], tf["den"]).evaluate(w)
    t = _muad_claim(w, 20 * np.log10(abs(H)), np.degrees(np.unwrap(np.angle(H))))
    (a, b), = t.outside["upper gain"]
    step = w[1] / w[0]
    assert lo_t / step <= a <= lo_t * step and hi_t / step <= b <= hi_t * step
    assert t.outcome == "fail"


def test_random_error_never_turns_a_difference_into_a_pass():
    gain = np.full(W.size, 2.0)  # 2 dB: outside the upper gain envelope around 1-5 rad/s
    phase = np.zeros(W.size)
    assert _muad_claim(W, gain, phase).outcome == "fail"  # exact: shown outside
    noisy = _muad_claim(W, gain, phase, np.full(W.size, 0.5), np.zeros(W.size))
    assert noisy.outcome == "inconclusive"  # the old rule called this inside
    assert "estimate itself lies outside" in noisy.resolve()
    assert _muad_claim(W, gain, phase, np.full(W.size, 0.1), np.zeros(W.size)).outcome == "fail"
    small = np.full(W.size, 0.3)
    assert _muad_claim(W, small, phase, np.full(W.size, 0.1), np.full(W.size, 1.0)
                       ).outcome == "pass"


def test_a_noticeable_delay_on_a_short_noisy_record_never_reads_no_difference():
    """The issue's case: a clean baseline; a candidate with 0.15 s added delay, flown on a
    short noisy record, coherent only below 2 rad/s. The old rule compared the coherent
    band only and read PASS; now the required band (0.3-10 rad/s) holds frequencies
    without coherent data, so at best inconclusive, and where the delay's phase is
    resolved beyond the envelope, a fail."""
    base = _fr("q_orig", [1.0, 1.0], [1.0, 1.4, 1.0], eps=0.005)
    coh = np.where(W < 2.0, 0.8, 0.3)
    cand = _fr("q_new", [1.0, 1.0], [1.0, 1.4, 1.0], delay=0.15, eps=0.25, coherence=coh)
    c = compare(id="x", kind="redesign_transparency", baseline=Side("a", base),
                candidate=Side("b", cand), tolerances=Tolerances(band=(0.3, 10.0)))
    assert c.verdict == "inconclusive"
    assert any("no coherent data" in p.sentence for p in c.components)
    clean = _fr("q_new", [1.0, 1.0], [1.0, 1.4, 1.0], delay=0.15, eps=0.005)
    c2 = compare(id="x", kind="redesign_transparency", baseline=Side("a", base),
                 candidate=Side("b", clean), tolerances=Tolerances(band=(0.3, 10.0)))
    assert c2.verdict == "fail"  # -8.6 deg per rad/s: past the lower phase envelope


def _fit(name, values, stderr, fixed=()):
    params = {k: ParamResult(k, v, k in fixed, float("nan") if k in fixed else stderr[k])
              for k, v in values.items()}
    return FitResult(name, "pitch_rate_4th", (name,), (0.3, 10.0), params, 1.0, "good", (),
                     CostConvention(), evaluate=lambda w, i: np.ones_like(w, complex))


def test_cap_uncertainty_is_first_order_propagation():
    vals = {"omega_sp": 1.3, "inv_T_theta2": 0.8, "zeta_sp": 0.6}
    se = {"omega_sp": 0.013, "inv_T_theta2": 0.04, "zeta_sp": 0.01}
    fa, fb = _fit("a", vals, se), _fit("b", vals, se, fixed=("inv_T_theta2",))
    va = Verdict("cap:a", "cap", "a", "fit", {"cap": 0.15, "zeta_sp": 0.6}, True, level=1,
                 level_range=(1, 1), outcome="pass")
    vb = Verdict("cap:b", "cap", "b", "fit", {"cap": 0.18, "zeta_sp": 0.6}, True, level=2,
                 level_range=(2, 2), outcome="pass")
    (d,) = criteria_differences([va], [vb], fa, fb, 0.95)
    cap = next(v for v in d.values if v.name == "cap")
    sa = 0.15 * math.hypot(2 * 0.013 / 1.3, 0.04 / 0.8)  # both parameters free
    sb = 0.18 * 2 * 0.013 / 1.3  # inv_T_theta2 fixed
    c = sidak_multiplier(0.95, 2)  # cap and zeta_sp, simultaneously
    assert cap.sigma == pytest.approx(math.hypot(sa, sb), rel=1e-12)
    assert cap.resolvable == pytest.approx(c * math.hypot(sa, sb), rel=1e-12)
    assert cap.significant  # 0.03 > 0.024
    assert d.level_changed and d.level_claim() == "fail"  # Levels 1 and 2, both certain
    wide = dataclasses.replace(vb, level_range=(1, 2))
    (d2,) = criteria_differences([va], [wide], fa, fb, 0.95)
    assert d2.level_claim() == "inconclusive"
    same = dataclasses.replace(vb, level=1, level_range=(1, 1))
    (d3,) = criteria_differences([va], [same], fa, fb, 0.95)
    assert d3.level_claim() == "pass"


def test_parameter_tolerances_are_equivalence_tests():
    base = {"omega_sp": 1.3, "zeta_sp": 0.6, "inv_T_theta2": 0.8}
    se = {"omega_sp": 0.01, "zeta_sp": 0.01, "inv_T_theta2": 0.01}
    a = _fr("a", [1.0], [1.0, 1.4, 1.0])
    fa = _fit("a", base, se)
    tol = Tolerances(param_abs=0.05)
    c = sidak_multiplier(0.95, 3)
    for shift, se_b, outcome in ((0.01, 0.01, "pass"), (0.2, 0.01, "fail"),
                                 (0.01, 0.04, "inconclusive")):
        vals = {**base, "zeta_sp": 0.6 + shift}
        fb = _fit("b", vals, {**se, "zeta_sp": se_b})
        cmp = compare(id="x", kind="same_type_rating", baseline=Side("a", a, fa),
                      candidate=Side("b", a, fb), tolerances=tol)
        zeta = next(d for d in cmp.param_differences if d.name == "zeta_sp")
        assert zeta.outcome == outcome, (shift, se_b)
        assert zeta.resolvable == pytest.approx(c * math.hypot(0.01, se_b), rel=1e-12)
        part = next(p for p in cmp.components if p.name == "parameters")
        assert part.decides and part.outcome == outcome


def test_identical_sides_pass_and_a_delay_fails_model_following():
    a = _fr("q_model", [1.0, 1.0], [1.0, 1.4, 1.0])
    same = compare(id="x", kind="same_type_rating", baseline=Side("a", a), candidate=Side("b", a))
    assert same.verdict == "pass" and same.inside_muad
    np.testing.assert_allclose(same.ratio_gain_db, 0.0, atol=1e-12)
    lag = _fr("q_sim", [1.0, 1.0], [1.0, 1.4, 1.0], delay=0.1)  # -5.7 deg/rad/s
    c = compare(id="f", kind="model_following", baseline=Side("m", a), candidate=Side("s", lag),
                tolerances=Tolerances(required_band=(0.1, 1.0)))
    # phase -5.73 w deg against the lower phase envelope: inside at low frequency only
    assert c.verdict == "pass" and c.inside_muad
    following = c.components[0].sentence
    assert "following is shown accurate from 0.10 to" in following
    assert "lower phase envelope" in following
    strict = compare(id="f", kind="model_following", baseline=Side("m", a),
                     candidate=Side("s", lag))
    assert strict.verdict == "fail"


def test_tolerances_and_kinds():
    t = Tolerances(param_rel={"omega_sp": 0.1}, param_abs=0.02)
    assert t.param_allowance("omega_sp", 2.0) == pytest.approx(0.2)
    assert t.param_allowance("tau", 0.1) == pytest.approx(0.02)
    with pytest.raises(ValueError, match="unknown comparison kind"):
        compare(id="x", kind="typo", baseline=Side("a", _fr("a", [1], [1, 1])),
                candidate=Side("b", _fr("b", [1], [1, 1])))
    with pytest.raises(ValueError, match="confidence"):
        compare(id="x", kind="same_type_rating", baseline=Side("a", _fr("a", [1], [1, 1])),
                candidate=Side("b", _fr("b", [1], [1, 1])), confidence=1.2)
