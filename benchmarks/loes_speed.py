"""LOES fit speed: median time per fit for seed Eq. 6 and the simultaneous Eqs. 4+5 fit,
and one local least-squares polish with scipy.optimize.least_squares vs lmfit.

    python benchmarks/loes_speed.py
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes import fit, get_form
from fqcheck.loes import fitting as fitmod


def model(form: str, v: dict[str, float], lo: float, hi: float, name: str) -> FrequencyResponse:
    w = np.logspace(np.log10(lo), np.log10(hi), 191)
    n = len(w)
    rng = np.random.default_rng(0)
    H = get_form(form).response(w, v) * np.exp(0.01 * (rng.standard_normal(n)
                                                       + 1j * rng.standard_normal(n)))
    return FrequencyResponse(name, "u", name, w, H, np.full(n, 0.95), np.full(n, 0.01))


def median_time(fn, repeat: int) -> float:
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def main() -> None:
    col = model("second_order", {"K": 400, "zeta": 0.41, "omega": 20.4, "tau": 0.012}, 0.3, 30,
                "col")
    den = {"zeta_ph": 0.08, "omega_ph": 0.12, "zeta_sp": 0.6, "omega_sp": 1.5}
    q = model("pitch_rate_4th", {"K": 2.0, "inv_T_theta1": 0.05, "inv_T_theta2": 0.8,
                                 "tau": 0.1, **den}, 0.05, 10, "q")
    nz = model("normal_accel_4th", {"K": 0.05, "inv_T_nz1": 0.03, "inv_T_nz2": 0.2,
                                    "inv_T_nz3": 2.0, "inv_T_nz4": 6.0, "tau": 0.12, **den},
               0.05, 10, "nz")
    t6 = median_time(lambda: fit([col], "second_order", (0.3, 30)), 15)
    t45 = median_time(lambda: fit([q, nz], ["pitch_rate_4th", "normal_accel_4th"], (0.05, 10)), 5)
    t45f = median_time(lambda: fit([q, nz], ["pitch_rate_4th", "normal_accel_4th"], (0.05, 10),
                                   fixed={"zeta_ph": 0.08, "omega_ph": 0.12}), 5)
    print(f"Eq. 6 (second_order, 4 free)            median {t6 * 1e3:8.1f} ms per fit")
    print(f"Eqs. 4+5 simultaneous, 14 free          median {t45 * 1e3:8.1f} ms per fit")
    print(f"Eqs. 4+5 simultaneous, phugoid fixed    median {t45f * 1e3:8.1f} ms per fit")

    # one local polish from the same start: least_squares (analytic Jacobian, as used)
    # against lmfit's leastsq with the same residual (lmfit differentiates numerically)
    prob = fitmod._build([col], [get_form("second_order")], ["col"], (0.3, 30),
                    fitmod.CostConvention(), 0.6, {}, {}, {})
    prob.free = list(prob.params)
    start = {"K": 300.0, "zeta": 0.6, "omega": 15.0, "tau": 0.0}
    t_ls = median_time(lambda: fitmod._polish(prob, start, 1000), 30)
    try:
        import lmfit
    except ImportError:
        print("lmfit not installed: comparison skipped")
        return

    def resid(p: lmfit.Parameters) -> np.ndarray:
        return prob.residual({k: p[k].value for k in ("K", "zeta", "omega", "tau")})

    def run_lmfit() -> float:
        p = lmfit.Parameters()
        p.add("K", value=300.0)
        p.add("zeta", value=0.6, min=-1, max=5)
        p.add("omega", value=15.0, min=1e-4, max=1e4)
        p.add("tau", value=0.0, min=0, max=1)
        out = lmfit.minimize(resid, p, method="leastsq")
        return float(np.sum(out.residual**2))

    t_lm = median_time(run_lmfit, 30)
    c_ls = fitmod._polish(prob, start, 1000).cost
    print(f"one local polish, Eq. 6: least_squares {t_ls * 1e3:.2f} ms (cost {c_ls:.6g}), "
          f"lmfit leastsq {t_lm * 1e3:.2f} ms (cost {run_lmfit():.6g}); "
          f"lmfit/least_squares = {t_lm / t_ls:.1f}x")


if __name__ == "__main__":
    main()
