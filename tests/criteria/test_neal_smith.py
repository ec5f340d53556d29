"""Neal-Smith closure against an independent brute-force closure.

For each compensation angle on a 0.1 deg grid the test finds K_p by brentq on the closed-loop
phase at w_BW (no use of the module's closed-form K_p), checks the droop, and keeps the least
resonance. The module must agree, and its pilot must meet the requirements it claims.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from fqcheck.criteria import CriterionInputs, Options, evaluate


def _theta(p: dict, w: np.ndarray | float) -> np.ndarray:
    s = 1j * np.asarray(w)
    return ((s + p["inv_T_theta2"]) * np.exp(-p["tau"] * s)
            / (s**2 + 2 * p["zeta_sp"] * p["omega_sp"] * s + p["omega_sp"] ** 2) / s)


def _pilot(w: np.ndarray | float, tl: float, ti: float) -> np.ndarray:
    s = 1j * np.asarray(w)
    return np.exp(-0.3 * s) * (tl * s + 1) / (ti * s + 1)


def _brute(p: dict, wbw: float = 3.0) -> tuple[float, float]:
    w = np.logspace(math.log10(wbw) - 2.5, math.log10(wbw) + 1.5, 1500)
    best = (math.nan, math.inf)
    for phi in np.arange(-85.0, 85.01, 0.1):
        tl = math.tan(math.radians(phi)) / wbw if phi > 0 else 0.0
        ti = math.tan(math.radians(-phi)) / wbw if phi < 0 else 0.0
        L0 = complex(_pilot(wbw, tl, ti) * _theta(p, wbw))

        def f(lk: float, L0: complex = L0) -> float:
            k = 10**lk
            return math.degrees(np.angle(k * L0 / (1 + k * L0))) + 90

        ks = np.linspace(-4, 4, 81)
        fs = [f(k) for k in ks]
        for a, b, fa, fb in zip(ks[:-1], ks[1:], fs[:-1], fs[1:], strict=True):
            if fa * fb < 0 and abs(fa - fb) < 180:
                k = 10 ** brentq(f, a, b, xtol=1e-12)
                L = k * _pilot(w, tl, ti) * _theta(p, w)
                T_db = 20 * np.log10(np.abs(L / (1 + L)))
                if T_db[w <= wbw].min() >= -3.0 and T_db.max() < best[1]:
                    best = (phi, float(T_db.max()))
    return best


@pytest.mark.parametrize("p", [  # the parameters of the closure cases in cases/neal_smith.yaml
    {"inv_T_theta2": 1.5, "zeta_sp": 0.7, "omega_sp": 4.0, "tau": 0.05},
    {"inv_T_theta2": 1.2, "zeta_sp": 0.5, "omega_sp": 5.0, "tau": 0.02},
    {"inv_T_theta2": 0.8, "zeta_sp": 0.7, "omega_sp": 2.0, "tau": 0.1},
])
@pytest.mark.parametrize("wbw", [3.0, 3.5])
def test_against_brute_force(p: dict, wbw: float) -> None:
    v = evaluate("neal_smith", CriterionInputs(params=p), Options(neal_smith_omega_bw=wbw))
    phi, res = _brute(p, wbw)
    assert v.values["compensation_deg"] == pytest.approx(phi, abs=0.15)
    assert v.values["resonance_db"] == pytest.approx(res, abs=0.05)
    assert v.values["resonance_db"] <= res + 1e-9  # the optimum, not just near it
    # the returned pilot meets the requirements
    assert v.values["omega_bw"] == wbw
    L = v.values["K_p"] * _pilot(wbw, v.values["T_L"], v.values["T_I"]) * _theta(p, wbw)
    assert math.degrees(np.angle(L / (1 + L))) == pytest.approx(-90.0, abs=1e-6)
    assert v.values["droop_db"] >= -3.0 - 1e-6
