"""Monte-Carlo accuracy of LOES parameters from piloted sweeps: fqcheck vs a naive fit.

Run: ``python benchmarks/loes_accuracy.py`` (a few seeds per case, a few minutes on a
shared 2-core machine) or ``--full`` (24 seeds per case, the tables quoted in docs/loes.md);
``--seeds N`` and ``--cases a,b`` choose.

For each case (``CASES``: lightly and heavily damped short periods, delays 0.05-0.25 s, a
high-order system with actuator and lead-lag, noise and turbulence levels, record
lengths) and seed, ``loes_sim`` simulates a record (independent of fqcheck's estimator),
and the same record goes through

* **fqcheck**: ``freqresp.identify`` (composite, defaults; grid as the pipeline makes it:
  30 points per decade over ``default_band`` with the fit's 20 cost points inserted;
  segments = the sweeps with 2 s of trim either side, as the example campaigns, or cut
  at the sweeps' ends, ``transport_cut``) and
  ``loes.fit(..., "pitch_rate_sp", fit_range)`` with the seed convention (K = 0.02, 20
  points), its standard errors as reported;
* **fqcheck, weighted**: the same response fitted with ``convention("weighted")``
  (statistically weighted option, docs/loes.md);
* **naive**: one ``scipy.signal.csd``/``welch`` H1 of the whole record (Hann, window
  2 periods of the fit range's low end, scipy's default 50 % overlap), gain and unwrapped
  phase interpolated linearly in ln omega to the 20 cost points, seed Eq. 3 fitted by
  ``scipy.optimize.least_squares`` started *at the truth* (an advantage to the baseline);

and the Cramer-Rao bound of the record (``fqcheck.loes.crb``: output-error Fisher
information of the DFT lines of each segment inside the fit range, the exact noise PSD).

Printed: RMS error per parameter (fqcheck, naive, ratio); efficiency RMS / CRB; the
coverage of the reported 95 % intervals (value +- 1.96 stderr) and of the 68 % ones.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from scipy import optimize, signal

sys.path.insert(0, str(Path(__file__).resolve().parent))

import loes_sim as sim

from fqcheck import freqresp
from fqcheck.data.timehistory import Channel, TimeHistory
from fqcheck.loes import convention, fit
from fqcheck.loes.cost import prepare_weighted
from fqcheck.loes.crb import cramer_rao, record_lines

PARAMS = sim.PARAMS
FORM = "pitch_rate_sp"

_T = sim.Case("transport", omega_sp=1.5, zeta_sp=0.55, inv_T_theta2=0.7, delay_s=0.20)
CASES = (
    _T,
    sim.Case("light", omega_sp=2.5, zeta_sp=0.25, inv_T_theta2=0.9, delay_s=0.10),
    sim.Case("heavy", omega_sp=1.2, zeta_sp=0.95, inv_T_theta2=0.6, delay_s=0.05),
    sim.Case("delay25", omega_sp=3.0, zeta_sp=0.40, inv_T_theta2=1.2, delay_s=0.25),
    sim.Case("high_order", omega_sp=1.8, zeta_sp=0.60, inv_T_theta2=0.8, delay_s=0.06,
             actuator=(25.0, 0.7), lead_lag=(1.5, 4.0)),
    replace(_T, name="transport_noisy", noise=0.20, turbulence=0.30),
    replace(_T, name="transport_1sweep", n_sweeps=1),
    replace(_T, name="transport_clean", noise=0.01, turbulence=0.01),
    replace(_T, name="transport_cut", trim_s=0.0),
)


@dataclass
class Run:
    errors: dict[str, dict[str, float]]  # method -> parameter -> estimate - truth
    stderr: dict[str, dict[str, float]]  # method -> parameter -> reported 1-sigma
    crb: dict[str, float]


def history(rec: sim.Record, trim_s: float) -> tuple[TimeHistory, tuple[tuple[int, int], ...]]:
    pad = round(trim_s * sim.SAMPLE_HZ)
    segs = tuple((max(0, a - pad), min(len(rec.q), b + pad)) for a, b in rec.segments)
    h = TimeHistory("bench", rec.time_s, float(sim.SAMPLE_HZ),
                    {"u": Channel("u", rec.u, "deg"), "q": Channel("q", rec.q, "deg/s")}, segs)
    return h, segs


def pipeline_grid(h: TimeHistory, fit_range: tuple[float, float]) -> np.ndarray:
    """The pipeline's grid: 30/decade over default_band, the 20 cost points inserted."""
    longest = max(b - a for a, b in h.segments) / h.sample_rate_hz
    g = freqresp.log_grid(*freqresp.default_band(h.sample_rate_hz, h.duration_s, longest))
    pts = np.logspace(np.log10(fit_range[0]), np.log10(fit_range[1]), 20)
    dist = np.min(np.abs(np.log(g[:, None] / pts[None, :])), axis=1)
    return np.unique(np.concatenate([g[dist > 1e-3], pts]))


def naive(rec: sim.Record, case: sim.Case, truth: dict[str, float]) -> dict[str, float]:
    """Single-window scipy H1 of the whole record + seed Eq. 3 by least squares."""
    fs = float(sim.SAMPLE_HZ)
    nper = round(4.0 * np.pi / case.fit_range[0] * fs)
    f, puu = signal.welch(rec.u, fs, window="hann", nperseg=nper)
    _, puy = signal.csd(rec.u, rec.q, fs, window="hann", nperseg=nper)
    w = 2.0 * np.pi * f[1:]
    H = puy[1:] / puu[1:]
    pts = np.logspace(np.log10(case.fit_range[0]), np.log10(case.fit_range[1]), 20)
    g = np.interp(np.log(pts), np.log(w), 20.0 * np.log10(np.abs(H)))
    ph = np.interp(np.log(pts), np.log(w), np.degrees(np.unwrap(np.angle(H))))
    x0 = np.array([truth[p] for p in PARAMS])

    def resid(x: np.ndarray) -> np.ndarray:
        hm = sim.pitch_rate_sp(pts, x)
        dp = ph - np.degrees(np.unwrap(np.angle(hm)))
        dp -= 360.0 * np.round(np.mean(dp) / 360.0)
        return np.concatenate([g - 20.0 * np.log10(np.abs(hm)), np.sqrt(0.02) * dp])

    sol = optimize.least_squares(resid, x0, xtol=1e-12, ftol=1e-12, gtol=1e-12)
    return dict(zip(PARAMS, (float(v) for v in sol.x), strict=True))


def weighted_truth(case: sim.Case, fr: freqresp.FrequencyResponse,
                   start: dict[str, float]) -> dict[str, float]:
    """A high-order system's equivalent under the weighted option's own weights: the
    exact response fitted (scipy least squares, no smoothing) at the points and with the
    weights ``prepare_weighted`` gives this record. Each weighting defines its own
    equivalent system of a high-order one; this is the one the weighted estimate aims at."""
    m = prepare_weighted(fr, "q", case.fit_range, 0.6)
    h = case.q_over_u(m.omega)
    g, ph = 20.0 * np.log10(np.abs(h)), np.degrees(np.unwrap(np.angle(h)))
    sw, k = np.sqrt(m.weight), float(m.phase_weight or 0.0)

    def resid(x: np.ndarray) -> np.ndarray:
        hm = sim.pitch_rate_sp(m.omega, x)
        dp = ph - np.degrees(np.unwrap(np.angle(hm)))
        dp -= 360.0 * np.round(np.mean(dp) / 360.0)
        return np.concatenate([sw * (g - 20.0 * np.log10(np.abs(hm))), np.sqrt(k) * sw * dp])

    sol = optimize.least_squares(resid, np.array([start[p] for p in PARAMS]), xtol=1e-12,
                                 ftol=1e-12, gtol=1e-12)
    return dict(zip(PARAMS, (float(v) for v in sol.x), strict=True))


def one_run(case: sim.Case, seed: int, truth: dict[str, float]) -> Run:
    rec = sim.simulate(case, seed)
    h, segs = history(rec, case.trim_s)
    fr = freqresp.identify(h, "u", "q", omega=pipeline_grid(h, case.fit_range))
    errors: dict[str, dict[str, float]] = {}
    stderr: dict[str, dict[str, float]] = {}
    for label, conv in (("fqcheck", None), ("weighted", convention("weighted"))):
        res = fit(fr, FORM, case.fit_range, convention=conv)
        ref = truth if label == "fqcheck" or not case.high_order else weighted_truth(
            case, fr, truth)
        errors[label] = {p: res.params[p].value - ref[p] for p in PARAMS}
        stderr[label] = {p: res.params[p].stderr for p in PARAMS}
    nv = naive(rec, case, truth)
    errors["naive"] = {p: nv[p] - truth[p] for p in PARAMS}
    lines = record_lines(rec.u, float(sim.SAMPLE_HZ), case.fit_range, segs)
    crb = cramer_rao(FORM, truth, PARAMS, lines, lambda w: sim.noise_psd(case, rec, w))
    return Run(errors, stderr, crb)


def rms(v: list[float]) -> float:
    return float(np.sqrt(np.mean(np.square(v))))


def fmt(x: float) -> str:
    return f"{x:.3g}" if abs(x) >= 1e-3 else f"{x:.2e}"


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """Wilson score interval of a binomial share k / n (95 %)."""
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return c - h, c + h


def tables(results: dict[str, list[Run]]) -> None:
    methods = ("fqcheck", "weighted")
    goal = {"zeta_sp": 0.5, "inv_T_theta2": 0.5, "tau": 0.5}
    for m in methods:
        print(f"\n## RMS error: {m} / naive, and the ratio (goal for fqcheck: <= 0.5 on "
              "zeta_sp, 1/T_theta2, tau; <= 1 on all; ! marks a miss)\n")
        print("| case | n | " + " | ".join(PARAMS) + " |")
        print("|---|---|" + "---|" * len(PARAMS))
        for name, runs in results.items():
            cells = []
            for p in PARAMS:
                a = rms([r.errors[m][p] for r in runs])
                b = rms([r.errors["naive"][p] for r in runs])
                miss = "!" if a / b > goal.get(p, 1.0) else ""
                cells.append(f"{fmt(a)} / {fmt(b)} = **{a / b:.2f}**{miss}")
            print(f"| {name} | {len(runs)} | " + " | ".join(cells) + " |")
        if m == "fqcheck":
            print("\nnaive RMS / CRB (an unbiased estimator cannot beat the CRB, so a ratio "
                  "fqcheck / naive below CRB / naive RMS is out of reach):")
            for name, runs in results.items():
                print(f"  {name}: " + ", ".join(
                    f"{p} {rms([r.errors['naive'][p] for r in runs]) / np.sqrt(np.mean([r.crb[p] ** 2 for r in runs])):.2f}"  # noqa: E501
                    for p in PARAMS))
    print("\n## Efficiency: RMS error / Cramer-Rao bound (goal <= 1.5); seed convention / "
          "weighted option; CRB in brackets\n")
    print("| case | " + " | ".join(PARAMS) + " |")
    print("|---|" + "---|" * len(PARAMS))
    for name, runs in results.items():
        cells = []
        for p in PARAMS:
            crb = float(np.sqrt(np.mean([r.crb[p] ** 2 for r in runs])))
            e = [rms([r.errors[m][p] for r in runs]) / crb for m in methods]
            cells.append(f"{e[0]:.2f} / {e[1]:.2f} ({fmt(crb)})")
        print(f"| {name} | " + " | ".join(cells) + " |")
    print("\n## Mean error / CRB (bias) and RMS of error / reported stderr (z), seed "
          "convention / weighted\n")
    print("| case | " + " | ".join(PARAMS) + " |")
    print("|---|" + "---|" * len(PARAMS))
    for name, runs in results.items():
        cells = []
        for p in PARAMS:
            crb = float(np.sqrt(np.mean([r.crb[p] ** 2 for r in runs])))
            b = [np.mean([r.errors[m][p] for r in runs]) / crb for m in methods]
            z = [rms([r.errors[m][p] / r.stderr[m][p] for r in runs]) for m in methods]
            cells.append(f"{b[0]:+.2f} / {b[1]:+.2f}; z {z[0]:.2f} / {z[1]:.2f}")
        print(f"| {name} | " + " | ".join(cells) + " |")
    for m in methods:
        print(f"\n## Coverage of the reported intervals ({m}): share of runs with |error| <= "
              "1.96 stderr (goal 90-98 %); 68 % interval in brackets\n")
        print("| case | " + " | ".join(PARAMS) + " |")
        print("|---|" + "---|" * len(PARAMS))
        pooled: dict[str, list[float]] = {p: [] for p in PARAMS}
        for name, runs in results.items():
            cells = []
            for p in PARAMS:
                z = np.array([abs(r.errors[m][p]) / r.stderr[m][p] for r in runs])
                pooled[p] += z.tolist()
                cells.append(_coverage_cell(z))
            print(f"| {name} | " + " | ".join(cells) + " |")
        print("| **all** | " + " | ".join(_coverage_cell(np.array(pooled[p])) for p in PARAMS)
              + " |")
        print("\n(* the Wilson 95 % interval of the share lies outside 90-98 %: the coverage "
              "differs from the goal by more than the sampling error of this many runs)")


def _coverage_cell(z: np.ndarray) -> str:
    k, n = int(np.sum(z <= 1.96)), len(z)
    lo, hi = wilson(k, n)
    flag = "*" if hi < 0.90 or lo > 0.98 else ""
    return f"{100 * k / n:.0f}{flag} ({100 * np.mean(z <= 1.0):.0f})"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full", action="store_true", help="24 seeds per case")
    ap.add_argument("--seeds", type=int, default=None)
    ap.add_argument("--cases", default="", help="comma-separated case names")
    args = ap.parse_args()
    n = args.seeds if args.seeds is not None else (24 if args.full else 4)
    chosen = [c for c in CASES if not args.cases or c.name in args.cases.split(",")]
    t0 = time.perf_counter()
    results: dict[str, list[Run]] = {}
    for case in chosen:
        truth = case.truth()
        base = 1000 * (1 + [c.name for c in CASES].index(case.name))  # independent per case
        results[case.name] = [one_run(case, base + s, truth) for s in range(n)]
        print(f"{case.name}: {n} seeds, truth " + ", ".join(f"{p} {truth[p]:.4g}"
                                                           for p in PARAMS)
              + f"  ({time.perf_counter() - t0:.0f} s)", flush=True)
    tables(results)
    print(f"\n{len(chosen)} cases x {n} seeds in {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
