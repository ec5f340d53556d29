"""python-control interop, tested as round trips against the systems that made the data.

Truth: analytic systems (python-control's own frequency responses of them, and their
coefficients); the figures asserted are the round-trip errors measured here.
"""

from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pytest

from fqcheck import api, freqresp, interop, loes
from fqcheck.data.models import TransferFunctionModel
from fqcheck.errors import DataError
from fqcheck.freqresp import units as fr_units

W = np.logspace(-1, 1.5, 80)
TRUE = {"K": 41.6, "zeta": 0.41, "omega": 20.4, "tau": 0.012}
NUM = [TRUE["K"]]
DEN = [1.0, 2 * TRUE["zeta"] * TRUE["omega"], TRUE["omega"] ** 2]


def _grid(fit_range: tuple[float, float]) -> np.ndarray:
    """W with the fit's cost frequencies in it: the fit sees the response, not an
    interpolation (as `fqcheck run` identifies every response)."""
    return freqresp.merge_points(W, loes.cost_frequencies(fit_range))


def _model_fr() -> freqresp.FrequencyResponse:
    fr = freqresp.model_response(TransferFunctionModel(tuple(NUM), tuple(DEN), TRUE["tau"]),
                                 _grid((0.3, 30)), name="col", input="Fcc", output="dcc")
    return fr_units.with_units(fr, "lbf", "in")


def test_frequency_response_to_frd_and_back_is_exact() -> None:
    fr = _model_fr()
    frd = interop.to_frd(fr)
    assert isinstance(frd, control.FrequencyResponseData)
    back = interop.from_frd(frd, input_units="lbf", output_units="in")
    assert np.array_equal(back.omega, fr.omega) and np.array_equal(back.H, fr.H)  # error 0
    assert (back.name, back.input, back.output, back.source) == ("col", "Fcc", "dcc", "model")
    assert np.all(back.coherence == 1) and np.all(back.random_error == 0)
    # a measured response keeps its errors only when they are given, both of them
    coh, eps = np.full(fr.omega.size, 0.9), np.full(fr.omega.size, 0.05)
    meas = interop.from_frd(frd, coherence=coh, random_error=eps)
    assert meas.source == "measured" and np.array_equal(meas.coherence, coh)
    with pytest.raises(DataError, match="needs both"):
        interop.from_frd(frd, coherence=coh)


def test_fit_to_transfer_function_reproduces_the_fit_and_the_generating_system() -> None:
    fit = loes.fit(_model_fr(), "second_order", (0.3, 30))
    sys, delay = interop.transfer_function(fit)
    assert isinstance(sys, control.TransferFunction)
    h = np.asarray(sys(1j * W)).ravel() * np.exp(-1j * W * delay)
    # the transfer function is the fit's own LOES: rounding only
    assert np.max(np.abs(h / fit.evaluate(W, 0) - 1)) < 1e-12
    assert not any("interpolated" in w for w in fit.warnings)
    # and the fit recovers the system that made the data
    np.testing.assert_allclose(np.asarray(sys.num[0][0], float), NUM, rtol=1e-9)
    np.testing.assert_allclose(np.asarray(sys.den[0][0], float), DEN, rtol=1e-9)
    assert delay == pytest.approx(TRUE["tau"], abs=1e-8)


def test_pade_option_folds_the_delay_in() -> None:
    fit = loes.fit(_model_fr(), "second_order", (0.3, 30))
    sys, delay = interop.transfer_function(fit, pade=6)
    assert delay == 0.0
    exact = fit.evaluate(W, 0)
    h = np.asarray(sys(1j * W)).ravel()
    # a (6, 6) Pade approximant of e^(-0.012 s) is all-pass: the gain is exact and the
    # phase error below 1e-9 deg up to omega tau = 0.38 (measured 2e-14)
    assert np.max(np.abs(np.abs(h) / np.abs(exact) - 1)) < 1e-10
    dphi = np.degrees(np.abs(np.angle(h / exact)))
    assert np.max(dphi) < 1e-9


def test_a_simultaneous_fit_gives_each_response_its_system() -> None:
    w = _grid((0.3, 10))
    q = freqresp.model_response(TransferFunctionModel((2.0, 1.4), (1.0, 1.2, 2.25), 0.0), w,
                                name="q", input="F", output="q")
    nz = freqresp.model_response(TransferFunctionModel((0.5,), (1.0, 1.2, 2.25), 0.0), w,
                                 name="nz", input="F", output="nz")
    fit = loes.fit([q, nz], ["pitch_rate_sp", "normal_accel_sp"], (0.3, 10),
                   fixed={"tau": 0.0})
    sq, _ = interop.transfer_function(fit, "q")
    snz, _ = interop.transfer_function(fit, 1)
    np.testing.assert_allclose(np.asarray(sq.num[0][0], float), [2.0, 1.4], rtol=1e-6)
    np.testing.assert_allclose(np.asarray(snz.num[0][0], float), [0.5], rtol=1e-6)
    np.testing.assert_allclose(np.asarray(snz.den[0][0], float), [1.0, 1.2, 2.25], rtol=1e-6)


def test_a_model_dataset_given_as_a_python_control_system(tmp_path: Path) -> None:
    tf = control.tf([1.225 * 1.5, 1.225 * 1.5 * 0.7], [1.0, 1.715, 1.5])
    ss = control.ss(tf)
    spec = {
        "fqcheck": 1, "title": "python-control models",
        "datasets": {"as_tf": {"model": tf}, "as_ss": {"model": ss},
                     "delayed": {"model": interop.model_spec(tf, delay=0.1)}},
        "responses": {"tf": {"dataset": "as_tf", "omega": {"min": 0.1, "max": 10}},
                      "ss": {"dataset": "as_ss", "omega": {"min": 0.1, "max": 10}},
                      "d": {"dataset": "delayed", "omega": {"min": 0.1, "max": 10}}},
    }
    res = api.run(spec, base_dir=tmp_path)
    for rid, delay in (("tf", 0.0), ("ss", 0.0), ("d", 0.1)):
        fr = res.responses[rid]
        want = np.asarray(tf(1j * fr.omega)).ravel()
        want = want * np.exp(-1j * fr.omega * delay)
        assert np.max(np.abs(fr.H / want - 1)) < 1e-12, rid
    assert "num:" in res.spec_text  # the mapping's YAML text is what the Results carry


def test_model_spec_refuses_what_is_not_a_continuous_siso_system() -> None:
    with pytest.raises(DataError, match="discrete-time"):
        interop.model_spec(control.tf([1], [1, 0.5], 0.02))
    with pytest.raises(DataError, match="TransferFunction or StateSpace"):
        interop.model_spec("not a system")


def test_a_fit_between_the_grid_points_says_so() -> None:
    fr = freqresp.model_response(TransferFunctionModel(tuple(NUM), tuple(DEN), TRUE["tau"]), W)
    fit = loes.fit(fr, "second_order", (0.3, 30))
    assert any("20 cost points are not on the response's grid" in w for w in fit.warnings)
