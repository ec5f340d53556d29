"""compare: ratios, MUAD bands, tolerances, criteria side by side, against analytic answers."""

import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import freqresp
from fqcheck.compare import (
    Side,
    Tolerances,
    compare,
    contiguous_bands,
    criteria_differences,
    envelope_test,
    response_ratio,
)
from fqcheck.criteria.verdict import Verdict
from fqcheck.data import TransferFunctionModel
from fqcheck.loes.result import CostConvention, FitResult, ParamResult

ROOT = Path(__file__).resolve().parents[2]
W = freqresp.log_grid(0.1, 10.0, 61)


def _fr(name, num, den, delay=0.0, eps=0.0):
    fr = freqresp.model_response(TransferFunctionModel(num, den, delay), W, name=name)
    if eps:
        from fqcheck.freqresp.response import FrequencyResponse
        fr = FrequencyResponse(fr.name, fr.input, fr.output, fr.omega, fr.H, fr.coherence,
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


def test_contiguous_bands_drop_single_points():
    w = np.arange(10.0) + 1
    m = np.array([1, 1, 0, 1, 0, 0, 1, 1, 1, 0], bool)
    assert contiguous_bands(w, m) == [(1.0, 2.0), (7.0, 9.0)]
    assert contiguous_bands(w, m, min_points=1) == [(1.0, 2.0), (4.0, 4.0), (7.0, 9.0)]


def test_tifs_lead_exceeds_upper_gain_where_the_generator_says():
    """The TIFS following error (a known lead-lag, examples/tifs_glt/truth.yaml) leaves the
    MUAD upper gain envelope over the band the generator computed independently."""
    rec = yaml.safe_load((ROOT / "examples/tifs_glt/truth.yaml").read_text())
    tf = rec["records"]["glt_sweeps"]["transfer_functions"]["q_tifs/q_model (model computer)"]
    lo_t, hi_t = rec["records"]["glt_sweeps"]["model_following"]["above_muad_upper_gain_rad_s"]
    w = freqresp.log_grid(0.1, 10.0, 301)
    H = TransferFunctionModel(tf["num"], tf["den"]).evaluate(w)
    t = envelope_test(w, 20 * np.log10(abs(H)), np.degrees(np.unwrap(np.angle(H))))
    (a, b), = t.outside_bands["upper gain"]
    step = w[1] / w[0]
    assert lo_t / step <= a <= lo_t * step and hi_t / step <= b <= hi_t * step
    assert not t.inside
    assert t.accurate_bands[0][0] == pytest.approx(0.1) and t.accurate_bands[0][1] < lo_t


def test_envelope_allows_for_random_error():
    gain = np.full(W.size, 2.0)  # 2 dB: outside the upper gain envelope around 1-5 rad/s
    phase = np.zeros(W.size)
    assert not envelope_test(W, gain, phase).inside
    t = envelope_test(W, gain, phase, np.full(W.size, 0.5), np.zeros(W.size))  # 2 sigma = 1 dB
    assert t.inside and t.raw_outside_bands["upper gain"] and t.n_unresolved > 0


def _fit(name, values, stderr, fixed=()):
    params = {k: ParamResult(k, v, k in fixed, float("nan") if k in fixed else stderr[k])
              for k, v in values.items()}
    return FitResult(name, "pitch_rate_4th", (name,), (0.3, 10.0), params, 1.0, "good", (),
                     CostConvention(), evaluate=lambda w, i: np.ones_like(w, complex))


def test_cap_uncertainty_is_first_order_propagation():
    vals = {"omega_sp": 1.3, "inv_T_theta2": 0.8, "zeta_sp": 0.6}
    se = {"omega_sp": 0.013, "inv_T_theta2": 0.04, "zeta_sp": 0.01}
    fa, fb = _fit("a", vals, se), _fit("b", vals, se, fixed=("inv_T_theta2",))
    va = Verdict("cap:a", "cap", "a", "fit", {"cap": 0.15, "zeta_sp": 0.6}, True, level=1)
    vb = Verdict("cap:b", "cap", "b", "fit", {"cap": 0.18, "zeta_sp": 0.6}, True, level=2)
    (d,) = criteria_differences([va], [vb], fa, fb)
    cap = next(v for v in d.values if v.name == "cap")
    sa = 0.15 * math.hypot(2 * 0.013 / 1.3, 0.04 / 0.8)  # both parameters free
    sb = 0.18 * 2 * 0.013 / 1.3  # inv_T_theta2 fixed
    assert cap.resolvable == pytest.approx(2 * math.hypot(sa, sb), rel=1e-12)
    assert cap.significant  # 0.03 > 0.021
    assert d.level_changed


def test_identical_sides_pass_and_a_delay_fails_model_following():
    a = _fr("q_model", [1.0, 1.0], [1.0, 1.4, 1.0])
    same = compare(id="x", kind="same_type_rating", baseline=Side("a", a), candidate=Side("b", a))
    assert same.verdict == "pass" and same.inside_muad
    np.testing.assert_allclose(same.ratio_gain_db, 0.0, atol=1e-12)
    lag = _fr("q_sim", [1.0, 1.0], [1.0, 1.4, 1.0], delay=0.1)  # -5.7 deg/rad/s
    c = compare(id="f", kind="model_following", baseline=Side("m", a), candidate=Side("s", lag),
                tolerances=Tolerances(required_band=(0.1, 1.0)))
    # phase -5.73 w deg against the lower phase envelope: inside at low frequency only
    assert c.verdict == "pass" and not c.inside_muad
    # from the bottom of the coherent band, 0.10 or 0.11 rad/s as the release's
    # spectral estimate happens to round (numpy 1.26 / scipy 1.11 give 0.11)
    assert re.search(r"following is accurate from 0\.1[01] to", c.reasons[1])
    assert "lower phase envelope" in c.reasons[1]
    strict = compare(id="f", kind="model_following", baseline=Side("m", a),
                     candidate=Side("s", lag))
    assert strict.verdict == "fail"


def test_tolerances_name_the_bad_key():
    with pytest.raises(ValueError, match="unknown tolerance 'spred'"):
        Tolerances.from_mapping({"spred": 1}, 0.6)
    with pytest.raises(ValueError, match="required_band"):
        Tolerances.from_mapping({"required_band": [3, 1]}, 0.6)
    t = Tolerances.from_mapping({"param_rel": {"omega_sp": 0.1}, "param_abs": 0.02}, 0.6)
    assert t.param_allowance("omega_sp", 2.0) == pytest.approx(0.2)
    assert t.param_allowance("tau", 0.1) == pytest.approx(0.02)
    with pytest.raises(ValueError, match="unknown comparison kind"):
        compare(id="x", kind="typo", baseline=Side("a", _fr("a", [1], [1, 1])),
                candidate=Side("b", _fr("b", [1], [1, 1])))
