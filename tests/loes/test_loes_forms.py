"""Forms against direct polynomial evaluation (an independent truth)."""

from __future__ import annotations

import numpy as np
import pytest
from loes_helpers import grid

from fqcheck.errors import FitError
from fqcheck.loes import FORMS, custom_form, get_form
from fqcheck.loes.factors import Integrator, Quadratic, RealRoot


def _polys(form, v):
    num, den = np.array([1.0]), np.array([1.0])
    for poly, facs in (("num", form.numerator), ("den", form.denominator)):
        for f in facs:
            if isinstance(f, Integrator):
                c = [1.0, 0.0]
            elif isinstance(f, RealRoot):
                c = [1.0, v[f.a]]
            else:
                c = [1.0, 2 * v[f.zeta] * v[f.omega], v[f.omega] ** 2]
            if poly == "num":
                num = np.polymul(num, c)
            else:
                den = np.polymul(den, c)
    return num, den


@pytest.mark.parametrize("name", sorted(FORMS))
def test_form_matches_polynomials_and_phase_is_continuous(name):
    form = FORMS[name]
    rng = np.random.default_rng(7)
    v = {}
    for p in form.param_names:
        k = form.kind(p)
        v[p] = {"gain": 3.0, "delay": 0.15, "zeta": rng.uniform(0.1, 0.9)}.get(
            k, rng.uniform(0.05, 5.0))
    w = grid(0.01, 100.0)
    num, den = _polys(form, v)
    s = 1j * w
    H_true = v["K"] * np.polyval(num, s) / np.polyval(den, s) * np.exp(-s * v["tau"])
    np.testing.assert_allclose(form.response(w, v), H_true, rtol=1e-10)
    g, ph = form.gain_phase(w, v)
    np.testing.assert_allclose(g, 20 * np.log10(np.abs(H_true)), atol=1e-9)
    ref = np.degrees(np.unwrap(np.angle(H_true)))
    off = ph[0] - ref[0]
    assert abs(off / 360 - round(off / 360)) < 1e-9  # same phase up to a 360 deg branch
    np.testing.assert_allclose(ph, ref + off, atol=1e-7)


def test_seed_eq6_phase_limits():
    # K/(s^2 + 2 zeta w s + w^2): phase -90 deg at omega = w, gain K/(2 zeta w^2)
    f = get_form("second_order")
    v = {"K": 400.0, "zeta": 0.41, "omega": 20.4, "tau": 0.0}
    g, ph = f.gain_phase(np.array([20.4]), v)
    assert ph[0] == pytest.approx(-90.0, abs=1e-12)
    assert g[0] == pytest.approx(20 * np.log10(400 / (2 * 0.41 * 20.4**2)), abs=1e-12)


def test_parameter_names_are_the_contract():
    assert FORMS["pitch_rate_4th"].param_names == (
        "K", "inv_T_theta1", "inv_T_theta2", "zeta_ph", "omega_ph", "zeta_sp", "omega_sp", "tau")
    assert FORMS["normal_accel_4th"].param_names == (
        "K", "inv_T_nz1", "inv_T_nz2", "inv_T_nz3", "inv_T_nz4", "zeta_ph", "omega_ph",
        "zeta_sp", "omega_sp", "tau")
    assert FORMS["first_over_first"].param_names == ("K", "zero", "pole", "tau")
    assert FORMS["roll_full"].param_names == (
        "K", "zeta_phi", "omega_phi", "inv_T_S", "inv_T_R", "zeta_d", "omega_d", "tau")


def test_custom_form_and_errors():
    f = custom_form("lead_lag", {"numerator": {"real": ["a"]},
                                 "denominator": {"s": 1, "quadratic": [["z", "w"]]},
                                 "delay": None})
    assert f.param_names == ("K", "a", "z", "w")
    w = np.array([0.5, 2.0])
    v = {"K": 2.0, "a": 1.0, "z": 0.5, "w": 3.0}
    s = 1j * w
    np.testing.assert_allclose(f.response(w, v), 2 * (s + 1) / (s * (s * s + 3 * s + 9)))
    assert isinstance(f.denominator[0], Integrator) and isinstance(f.denominator[1], Quadratic)
    with pytest.raises(FitError, match="quadratic"):
        custom_form("bad", {"denominator": {"quadratic": ["z"]}})
    with pytest.raises(FitError, match="unknown key"):
        custom_form("bad", {"denominator": {"poles": ["p"]}})
    with pytest.raises(FitError, match="did you mean 'pitch_rate_sp'"):
        get_form("pitch_rate_SP")
