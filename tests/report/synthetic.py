"""A realistic synthetic campaign built from analytic objects (no pipeline).

The truth: second-order feel systems (seed Eq. 6) and short-period pitch
responses, evaluated exactly, with seeded multiplicative noise and a coherence
that falls off at the ends of the band like a piloted sweep's.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from fqcheck.compare.comparison import Comparison, Component, ParamDifference
from fqcheck.criteria.bands import DifferenceBand
from fqcheck.criteria.verdict import BoundaryRef, Verdict
from fqcheck.data.findings import Finding
from fqcheck.data.timehistory import Channel, TimeHistory
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.result import CostConvention, FitResult, ParamResult, ResponseFit
from fqcheck.report.records import RecordTrace, trace
from fqcheck.report.results import DatasetSummary, InputFile, Results

#: The run's start in every synthetic campaign (the report's date without SOURCE_DATE_EPOCH).
STARTED = "2024-06-01T12:00:00Z"
#: The amplitude the synthetic force transducer clips at, lb (condition 0 only).
CLIP_LB = 8.0


def record(ds: str, clip: bool) -> RecordTrace:
    """Two 60 s sweeps at 50 Hz: force Fcc (clipped at CLIP_LB when ``clip``), column
    position dcc and pitch rate q."""
    t = np.arange(0, 120.0, 0.02)
    f = 10.0 * np.sin(2 * np.pi * (0.05 + 0.02 * (t % 60.0)) * (t % 60.0))
    if clip:
        f = np.clip(f, -CLIP_LB, CLIP_LB)
    h = TimeHistory(ds, t, 50.0, {"Fcc": Channel("Fcc", f, "lb"),
                                  "dcc": Channel("dcc", 0.3 * f, "in"),
                                  "q": Channel("q", 0.5 * np.gradient(f, t), "deg/s")},
                    segments=((0, 3000), (3000, 6000)))
    return trace(h, ["Fcc", "dcc"], ["dcc", "q"], ((2.0, 62.0), (70.0, 130.0)))

CONVENTION = CostConvention()

# text a spec author (or an attacker) might put in a title: rendered as text, never run
HOSTILE = '<script>alert(1)</script> <img src="file:///etc/passwd"> {{ 7*7 }} $x$ &amp;'



def second_order(K: float, w: float, zeta: float, tau: float) -> Callable[[np.ndarray], np.ndarray]:
    """Seed Eq. 6: K e^(-tau s) / (s^2 + 2 zeta w s + w^2)."""

    def h(omega: np.ndarray) -> np.ndarray:
        s = 1j * np.asarray(omega, dtype=float)
        return K * np.exp(-tau * s) / (s**2 + 2 * zeta * w * s + w**2)

    return h


def short_period(
    K: float, w: float, zeta: float, T2: float, tau: float
) -> Callable[[np.ndarray], np.ndarray]:
    """q/F = K (s + 1/T2) e^(-tau s) / (s^2 + 2 zeta w s + w^2)."""

    def h(omega: np.ndarray) -> np.ndarray:
        s = 1j * np.asarray(omega, dtype=float)
        return K * (s + 1 / T2) * np.exp(-tau * s) / (s**2 + 2 * zeta * w * s + w**2)

    return h


# MUAD envelopes as the NASA Dryden LoesBound.m gives them, with no delay factor on the
# phase envelopes (test-side evaluation only; fqcheck ships the same in boundaries/muad.yaml).
_MUAD = {
    "upper_gain_db": ((3.16, 31.61, 22.79), (1, 27.14, 1.84), 0.0),
    "lower_gain_db": ((0.095, 9.92, 2.15), (1, 11.6, 4.95), 0.0),
    "upper_phase_deg": ((68.89, 1100.12, -275.22), (1, 39.94, 9.99), 0.0),
    "lower_phase_deg": ((475.32, 184100, 29460), (1, 11.66, 0.039), 0.0),
}


def muad_envelopes(omega: np.ndarray) -> dict[str, np.ndarray]:
    """Gain of the gain envelopes (dB) and phase of the phase envelopes (deg)."""
    s = 1j * np.asarray(omega, dtype=float)
    out = {}
    for key, (num, den, delay) in _MUAD.items():
        h = np.polyval(num, s) / np.polyval(den, s) * np.exp(delay * s)
        if key.endswith("gain_db"):
            out[key] = 20 * np.log10(np.abs(h))
        else:
            out[key] = np.degrees(np.unwrap(np.angle(h)))
    return out


def measured_response(
    name: str, h: Callable[[np.ndarray], np.ndarray], rng: np.random.Generator,
    inp: str = "Fcc", out: str = "dcc", lo: float = 0.1, hi: float = 40.0, n: int = 120,
) -> FrequencyResponse:
    omega = np.logspace(np.log10(lo), np.log10(hi), n)
    x = np.log10(omega)
    coh = np.clip(0.98 - 0.5 * np.exp(-((x - np.log10(lo)) / 0.25) ** 2)
                  - 0.45 * np.exp(-((np.log10(hi) - x) / 0.2) ** 2), 0.0, 1.0)
    eps = 0.02 + 0.2 * (1 - coh)
    noise = (1 + eps * rng.standard_normal(n)) * np.exp(1j * eps * rng.standard_normal(n))
    return FrequencyResponse(
        name=name, input=inp, output=out, omega=omega, H=h(omega) * noise, coherence=coh,
        random_error=eps, input_units="lb", output_units="in",
        method={"windows": [5, 10, 20, 40], "coherence_threshold": 0.6},
    )


def fit_of(
    name: str, fr: FrequencyResponse, params: dict[str, ParamResult],
    model: Callable[[dict[str, float]], Callable[[np.ndarray], np.ndarray]],
    rng_range: tuple[float, float] = (0.3, 30.0), form: str = "second_order",
    warnings: tuple[str, ...] = (),
) -> FitResult:
    values = {k: p.value for k, p in params.items()}
    h = model(values)
    w = np.logspace(np.log10(rng_range[0]), np.log10(rng_range[1]), CONVENTION.n_points)
    meas = np.interp(np.log10(w), np.log10(fr.omega), fr.H.real) + 1j * np.interp(
        np.log10(w), np.log10(fr.omega), fr.H.imag)
    mg = 20 * np.log10(np.abs(meas))
    mp = np.degrees(np.unwrap(np.angle(meas)))
    lg = 20 * np.log10(np.abs(h(w)))
    lp = np.degrees(np.unwrap(np.angle(h(w))))
    lp = lp + 360 * np.round(np.median(mp - lp) / 360)
    cost = float(np.sum((mg - lg) ** 2) + CONVENTION.K * np.sum((mp - lp) ** 2))
    rf = ResponseFit(fr.name, w, mg, mp, lg, lp, cost)
    return FitResult(
        name=name, form=form, responses=(fr.name,), range=rng_range, params=params,
        cost=cost, rating=CONVENTION.rating(cost), per_response=(rf,), convention=CONVENTION,
        evaluate=lambda omega, i: h(omega), n_starts=8, n_best_basin=7,
        correlation=np.array([[1.0, -0.42], [-0.42, 1.0]]), correlation_names=("omega", "zeta"),
        warnings=warnings,
    )


def p(
    name: str, value: float, stderr: float = float("nan"), fixed: bool = False,
    lo: float = -np.inf, hi: float = np.inf, at_bound: bool = False, units: str = "",
) -> ParamResult:
    return ParamResult(name, value, fixed, stderr, lo, hi, at_bound, units)


def _so(v: dict[str, float]) -> Callable[[np.ndarray], np.ndarray]:
    return second_order(v["K"], v["omega"], v["zeta"], v["tau"])


def _sp(v: dict[str, float]) -> Callable[[np.ndarray], np.ndarray]:
    return short_period(v["K_q"], v["omega_sp"], v["zeta_sp"], v["T_theta2"], v["tau"])


TAU_BOUNDS = [
    BoundaryRef("mil-std-1797a", f"equivalent_time_delay.level_{lv}", lim,
                "MIL-STD-1797A via reference/criteria.md section 4", "1src")
    for lv, lim in ((1, 0.10), (2, 0.20), (3, 0.25))
]
MUAD_BOUND = BoundaryRef("mil-std-1797a", "muad.envelopes", "4 transfer functions, 0.1-10 rad/s",
                         "MIL-STD-1797A; Wood & Hodgkinson", "2src")
CAP_BOUNDS = tuple(
    BoundaryRef("mil-std-1797a", f"cap.C.level_{lv}.{q}", rng,
                "MIL-STD-1797A via reference/criteria.md section 4",
                "unverified" if rng == (0.096, 10.0) else "2src",
                units="1/(g s^2)" if q == "cap" else "-")
    for lv, q, rng in ((1, "cap", (0.16, 3.6)), (1, "zeta_sp", (0.35, 1.30)),
                       (2, "cap", (0.05, 10.0)), (2, "zeta_sp", (0.25, 2.00)))
)


def make_results(
    n_conditions: int = 2, seed: int = 1, title: str = "Boeing 717 control column redesign",
    aircraft: str = "Boeing 717-200", hostile: str = "",
) -> Results:
    """A campaign: per condition an original and a new column (Eq. 6) and one pitch-rate
    fit; checks on each; one transparency comparison per condition.

    ``hostile`` is appended to ids and free text to exercise escaping.
    """
    rng = np.random.default_rng(seed)
    datasets, responses, fits, fit_datasets, records, response_datasets = {}, {}, {}, {}, {}, {}
    checks, comparisons, findings = [], [], []
    configs = ["cruise", "approach", "climb", "landing", "cruise-high", "holding"]
    for k in range(n_conditions):
        cfg = configs[k % len(configs)] + (f"-{k}" if k >= len(configs) else "")
        ds = f"{cfg}{hostile}"
        datasets[ds] = DatasetSummary(
            ds, "measured", f"../examples/717_column/{cfg}.csv",
            {"config": cfg, "altitude_ft": 31000 - 9000 * (k % 4), "V_tas_mps": 230 - 30 * (k % 4)},
            duration_s=240.0, sample_rate_hz=50.0,
        )
        records[ds] = record(ds, clip=k == 0)
        truth_orig = (1.8, 20.4, 0.41, 0.012)
        truth_new = (1.8, 19.8, 0.45, 0.014)
        pairs = []
        for label, truth in (("orig", truth_orig), ("new", truth_new)):
            rid = f"col_{label}_{cfg}{hostile}"
            fr = measured_response(rid, second_order(truth[0] * truth[1] ** 2, *truth[1:]), rng)
            responses[rid] = fr
            response_datasets[rid] = ds
            K = truth[0] * truth[1] ** 2 * (1 + 0.01 * rng.standard_normal())
            params = {
                "K": p("K", K, 0.02 * K, units="in/lb"),
                "omega": p("omega", truth[1] * 1.01, 0.3, lo=0.5, hi=100, units="rad/s"),
                "zeta": p("zeta", truth[2] * 0.98, 0.015, lo=0.05, hi=3),
                "tau": p("tau", 0.0, lo=0.0, hi=0.3, at_bound=True, units="s", stderr=0.004),
            }
            fid = f"{rid}"
            fits[fid] = fit_of(fid, fr, params, _so)
            fit_datasets[fid] = ds
            pairs.append(fid)
            rf = fits[fid].per_response[0]
            checks.append(Verdict(  # value names and details as fqcheck.criteria.muad gives
                id=f"muad_{fid}", criterion="muad", subject=fid, subject_kind="fit",
                values={"worst_gain_excursion_db": -0.8, "worst_gain_excursion_omega": 2.75,
                        "worst_phase_excursion_deg": -4.1, "worst_phase_excursion_omega": 1.19,
                        "n_points": float(len(rf.omega)), "n_outside": 0.0,
                        "band_low": float(rf.omega[0]), "band_high": float(rf.omega[-1])},
                passed=True, boundaries=(MUAD_BOUND,), margin=0.8, margin_units="dB",
                details={"omega": rf.omega.tolist(), "dgain_db": rf.mismatch_gain_db.tolist(),
                         "dphase_deg": rf.mismatch_phase_deg.tolist()},
            ))
        # pitch-rate LOES with fixed zero and a Level-2 delay
        rid = f"q_{cfg}{hostile}"
        truth = (2.0, 1.36, 0.81, 1.4, 0.2)
        fr = measured_response(rid, short_period(*truth), rng, inp="dcc", out="q")
        responses[rid] = fr
        response_datasets[rid] = ds
        params = {
            "K_q": p("K_q", 2.03, 0.05, units="deg/s/in"),
            "omega_sp": p("omega_sp", 1.36, 0.04, lo=0.3, hi=10, units="rad/s"),
            "zeta_sp": p("zeta_sp", 0.81, 0.03, lo=0.05, hi=3),
            "T_theta2": p("T_theta2", 1.4, fixed=True, units="s"),
            "tau": p("tau", 0.2, 0.01, lo=0.0, hi=0.3, units="s"),
        }
        fid = f"q_{cfg}{hostile}"
        fits[fid] = fit_of(fid, fr, params, _sp, (0.1, 10.0), "short_period",
                           warnings=("omega_sp and K_q are correlated (r = -0.91)",))
        fit_datasets[fid] = ds
        checks.append(Verdict(
            id=f"tau_e_{cfg}{hostile}", criterion="equivalent_time_delay", subject=fid,
            subject_kind="fit", values={"tau": 0.2}, passed=False, level=2, required_level=1,
            margin=-0.1, margin_units="s (tau)", boundaries=tuple(TAU_BOUNDS),
            level_uncertain=True, outcome="fail", confidence=0.95, level_range=(2, 2),
            outcome_reason="Level 2 on the estimate; 95 %: Level 2 over the confidence region "
                           "of tau.",
            details={"value_stderrs": {"tau": 0.0123}},
        ))
        n_alpha = (V_tas := 230.0 - 30 * (k % 4)) / 9.80665 / 1.4  # (V/g)(1/T_theta2)
        checks.append(Verdict(
            id=f"cap_{cfg}{hostile}", criterion="cap", subject=fid, subject_kind="fit",
            values={"cap": 1.36**2 / n_alpha, "zeta_sp": 0.81, "omega_sp": 1.36,
                    "n_alpha": n_alpha},
            # CAP = 1.36^2 / n_alpha ~ 0.11-0.13 < 0.16: Level 2 in Category C
            passed=False, level=2, required_level=1, margin=-0.04, margin_units="1/(g s^2)",
            boundaries=CAP_BOUNDS, outcome="inconclusive", confidence=0.95, level_range=(1, 2),
            outcome_reason="Level 2 on the estimate; 95 %: Level 1-2 over the confidence "
                           "region of zeta_sp, omega_sp.",
            resolve="the estimate itself lies outside the required boundary: more data would "
                    "most likely show a fail",
            details={"category": "C", "label": f"{cfg}, V {V_tas:g} m/s",
                     "value_stderrs": {"cap": 0.004, "zeta_sp": 0.03}},
        ))
        checks.append(Verdict(
            id=f"bandwidth_{cfg}{hostile}", criterion="bandwidth", subject=rid,
            subject_kind="response", values={}, passed=False, evaluated=False,
            reason="no theta response: the phase never reaches -180 deg below 40 rad/s",
        ))
        base, cand = (fits[f] for f in pairs)
        w = responses[base.responses[0]].omega
        ratio = responses[cand.responses[0]].H / responses[base.responses[0]].H
        keep = responses[base.responses[0]].coherence >= 0.6
        wk = w[keep]
        half = np.full(wk.shape, 0.4)
        comparisons.append(Comparison(
            id=f"transparency_{cfg}{hostile}", kind="redesign_transparency",
            baseline=pairs[0], candidate=pairs[1], verdict="inconclusive" if k == 0 else "pass",
            components=(Component("MUAD col_new/col_orig", "inconclusive" if k == 0 else "pass",
                                  "Inconclusive over 0.3-10 rad/s: the 95 % band straddles the "
                                  "lower gain envelope from 0.30 to 2.97 rad/s.",
                                  "about 12.9x the record length (or 13x the sweeps), for the "
                                  "random error to clear the envelopes"),),
            resolve=("MUAD col_new/col_orig: about 12.9x the record length (or 13x the "
                     "sweeps), for the random error to clear the envelopes") if k == 0 else "",
            claim_omega=wk,
            claim_band=DifferenceBand(20 * np.log10(np.abs(ratio[keep])) - half,
                                      20 * np.log10(np.abs(ratio[keep])) + half, 3 * half),
            details={"band": [0.3, 10.0]},
            reasons=(f"the new column's response stays inside the MUAD envelopes over "
                     f"0.3-10 rad/s at {cfg}{hostile}",
                     "no parameter difference exceeds what the data can resolve"),
            omega=w[keep], ratio_gain_db=20 * np.log10(np.abs(ratio[keep])),
            ratio_phase_deg=np.degrees(np.unwrap(np.angle(ratio[keep]))), inside_muad=True,
            param_differences=tuple(
                ParamDifference(n, base.value(n), cand.value(n), cand.value(n) - base.value(n),
                                2 * np.hypot(base.params[n].stderr, cand.params[n].stderr),
                                False)
                for n in ("omega", "zeta")
            ),
        ))
        findings.append(Finding(ds, "record_length", "warning",
                                "the 240 s record identifies down to 0.13 rad/s; "
                                "the q fit range starts at 0.1 rad/s"))
    findings.append(Finding(next(iter(responses)), "coherence", "info",
                            "coherence below 0.6 above 30 rad/s (12 points excluded)"))
    spec_text = (f"fqcheck: 1\ntitle: {title}\naircraft: {aircraft}\n"
                 "datasets:\n  cruise:\n    file: ../examples/717_column/cruise.csv\n")
    return Results(
        title=title, spec_path="specs/717_column.yaml",
        spec_sha256="3f7a" + "0" * 56 + "beef",
        spec_text=spec_text,
        inputs=tuple(InputFile(f"../examples/717_column/{d.condition['config']}.csv",
                               f"{i:02d}" + "ab" * 31) for i, d in enumerate(datasets.values())),
        datasets=datasets, responses=responses, fits=fits, checks=tuple(checks),
        comparisons=tuple(comparisons), findings=tuple(findings), convention=CONVENTION,
        boundaries=(MUAD_BOUND, *TAU_BOUNDS, *CAP_BOUNDS),
        versions={"fqcheck": "0.1.0", "numpy": np.__version__},
        aircraft=aircraft, purpose="Redesign transparency of the control column feel system",
        data_date="2003-05-14", fit_datasets=fit_datasets, records=records,
        response_datasets=response_datasets,
        provenance={"started": STARTED, "spec_commit": "0123456789abcdef" * 2 + "01234567",
                    "spec_dirty": "no", "spec_file_modified": "no"},
    )
