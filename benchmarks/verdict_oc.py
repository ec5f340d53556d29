"""Operating characteristics of the verdict rule: how often a comparison passes, fails or is
inconclusive when the true difference is known.

Run: ``python benchmarks/verdict_oc.py`` (about 5 min on 2 cores; ``--runs 200`` for the
figures quoted in docs/statistics.md; ``--jobs N`` worker processes, default 2).

The example generator's piloted sweeps (``examples/sweepgen``: the pilot model, the 717
cruise airframe and column, Dryden turbulence, the 717 sensors) are flown twice per run,
baseline and candidate, with independent pilot remnant, turbulence and sensor noise, and
fqcheck identifies each (composite H1) and compares them (``redesign_transparency`` over
a required band of 0.3-10 rad/s, the fit range of the shipped column and end-to-end fits).
The candidate differs from the baseline by a known added time delay sized as a fraction
of the MUAD lower phase envelope over the band (the largest |phase| / |envelope|):
0 (the same aircraft), 0.8 (just inside), 1.2 (just outside) and 3 (far outside), and
in a last row by a column gain change of 1.2 times the narrowest gain envelope. Records:

- ``column``: column force to column position (the feel system, like the shipped 717
  column records); noise: the 717 position sensor's noise x0.25 / x1 (shipped) / x4;
- ``end-to-end``: column force to pitch rate through airframe and turbulence; noise: gust
  sigma_w 0 / 0.3 m/s (the shipped 717 cruise) / 0.6 m/s;
- lengths: two sweeps (the shipped records, ~250 s) or one (~125 s).

Printed per case: the fractions of pass / fail / inconclusive with the rule of
``fqcheck.criteria.confidence`` at 95 %; ``old pass``, the pass fraction of the rule it
replaced (a 2-sigma allowance, the coherent band only, single points ignored) run on the
same records; and for the same aircraft ``bound``, the largest pass fraction any rule
valid at 95 % could have on such records (the power of the optimal equivalence test at
the hardest frequency: P(L + z sigma <= d <= U - z sigma), z = 1.645, d ~ N(0, sigma)).

Goals (issue 14): a true difference outside the envelope passes in at most 5 % of runs,
whatever the noise; the same aircraft on records like the shipped ones passes in at
least 90 %.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
import zlib
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import warnings

import numpy as np
from scipy import signal, stats

ROOT = Path(__file__).resolve().parents[1]
for _p in (ROOT, ROOT / "examples"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

from sweepgen.atmosphere import TurbulenceSpec, dryden_w  # noqa: E402
from sweepgen.constants import INTERNAL_HZ  # noqa: E402
from sweepgen.models import Airframe, FeelSystem, airframe_ss  # noqa: E402
from sweepgen.pilot import Sweep, SweepPlan, Trim, lowpass_noise, render_timeline  # noqa: E402
from sweepgen.sensors import Sensor, measure  # noqa: E402

from fqcheck import freqresp  # noqa: E402
from fqcheck.compare import Side, Tolerances, compare, response_ratio  # noqa: E402
from fqcheck.criteria.muad import muad_envelopes  # noqa: E402
from fqcheck.data.timehistory import Channel, TimeHistory  # noqa: E402

BAND = (0.3, 10.0)
FS_HZ = 50
CONFIDENCE = 0.95
# the 717 cruise condition of examples/sweepgen/campaigns/boeing717.py (original column)
AIRFRAME = Airframe(V_tas_mps=230.0, omega_sp=2.00, zeta_sp=0.27, inv_T_theta2=0.72,
                    omega_ph=0.055, zeta_ph=0.040, X_alpha=8.0, nz_per_unit=1.0 / 7.5,
                    delay_s=0.030, lever_m=3.5)
FEEL = FeelSystem(static_gain_in_per_lb=0.100, omega=20.4, zeta=0.41, delay_s=0.004)
PLAN = SweepPlan(omega_end=38.0, top_cycles=6, amp_low=3.75, amp_mid=12.5, amp_high=20.0)
SENSORS = {"col_force": Sensor(0.15, 0.05), "col_pos": Sensor(0.004, 0.002),
           "q": Sensor(0.03, 0.005)}


@dataclass(frozen=True)
class Case:
    record: str  # "column" or "end-to-end"
    noise: str  # "low", "shipped", "high"
    sweeps: int
    truth: str  # "none", "0.8", "1.2", "3.0", "gain 1.2"


def _phase_fraction_per_second(omega: np.ndarray) -> float:
    """max over the band of 57.3 omega / |lower phase envelope|: the envelope fraction one
    second of added delay would use."""
    _, _, _, lp = muad_envelopes(omega)
    return float(np.max(np.degrees(omega) / np.abs(lp)))


GRID = freqresp.log_grid(0.05, 50.0)
IN_BAND = GRID[(BAND[0] <= GRID) & (BAND[1] >= GRID)]
PER_SECOND = _phase_fraction_per_second(IN_BAND)
NARROWEST_GAIN_DB = float(np.min(np.abs(np.concatenate(muad_envelopes(IN_BAND)[:2]))))


def added_delay_s(fraction: float) -> float:
    """The added delay (whole ms) whose phase uses ``fraction`` of the envelope."""
    return round(fraction / PER_SECOND, 3)


def _discrete(num: np.ndarray, den: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    b, a, _ = signal.cont2discrete((num, den), 1.0 / INTERNAL_HZ, method="foh")
    return np.ravel(b), np.ravel(a)


def _shift(x: np.ndarray, delay_s: float) -> np.ndarray:
    n = round(delay_s * INTERNAL_HZ)
    return np.concatenate([np.full(n, x[0]), x[: len(x) - n]]) if n > 0 else x


def fly(seed: int, record: str, noise: str, sweeps: int, extra_delay_s: float,
        gain: float) -> TimeHistory:
    """One record at 50 Hz: the pilot's force, the column and (end-to-end) pitch rate."""
    rng = np.random.default_rng(seed)
    timeline = [Trim(4.0)]
    for k in range(sweeps):
        timeline += [Sweep(PLAN, f"sweep_{k + 1}"), Trim(12.0 if k + 1 < sweeps else 6.0)]
    t, force, events = render_timeline(tuple(timeline), rng)
    force = force + lowpass_noise(rng, len(t), 0.25, 12.0)
    feel = FEEL.model()
    col = signal.lfilter(*_discrete(np.asarray(feel.num) * gain, np.asarray(feel.den)),
                         _shift(force, feel.delay_s))
    sensors = dict(SENSORS)
    channels = {"col_force": force, "col_pos": col}
    if record == "column":
        mult = {"low": 0.25, "shipped": 1.0, "high": 4.0}[noise]
        sensors["col_pos"] = replace(SENSORS["col_pos"], noise_sd=0.004 * mult)
    else:
        sigma_w = {"low": 0.0, "shipped": 0.3, "high": 0.6}[noise]
        ac = airframe_ss(AIRFRAME)
        a_tf = signal.ss2tf(ac.A, ac.B, ac.C, ac.D, input=0)
        q = signal.lfilter(*_discrete(a_tf[0][0], a_tf[1]),
                           _shift(col, AIRFRAME.delay_s + extra_delay_s))
        if sigma_w > 0:
            g_tf = signal.ss2tf(ac.A, ac.B, ac.C, ac.D, input=1)
            dr = dryden_w(sigma_w, TurbulenceSpec(sigma_w).L_w_m, AIRFRAME.V_tas_mps)
            d_tf = signal.ss2tf(dr.A, dr.B, dr.C, dr.D)
            run_in = 60 * INTERNAL_HZ  # start the gust from (near) its stationary state
            white = rng.standard_normal(len(t) + run_in) * math.sqrt(INTERNAL_HZ)
            alpha_g = signal.lfilter(*_discrete(d_tf[0][0], d_tf[1]), white) / (
                AIRFRAME.V_tas_mps)
            q = q + signal.lfilter(*_discrete(g_tf[0][0], g_tf[1]), alpha_g)[run_in:]
        channels["q"] = q
    step = INTERNAL_HZ // FS_HZ
    sampled = {k: measure(v, sensors[k], rng, step) for k, v in channels.items()}
    segs = tuple((math.ceil(e["start_s"] * FS_HZ), math.floor(e["end_s"] * FS_HZ))  # type: ignore[operator]
                 for e in events if str(e["event"]).startswith("sweep"))
    return TimeHistory(f"run{seed}", t[::step], float(FS_HZ),
                       {k: Channel(k, v) for k, v in sampled.items()}, segs)


def old_rule_passes(base: freqresp.FrequencyResponse, cand: freqresp.FrequencyResponse) -> bool:
    """The rule issue 14 replaced: coherent points of the band only, a point outside only
    beyond 2 sigma of the ratio's error, and a band only from 2 adjacent points."""
    r = response_ratio(base, cand, coherence_threshold=0.6, band=BAND)
    if r.omega.size < 2:
        return False
    ug, lg, up, lp = muad_envelopes(r.omega)
    gs = np.nan_to_num(r.gain_sigma_db, nan=0.0)
    ps = np.nan_to_num(r.phase_sigma_deg, nan=0.0)
    beyond = ((r.gain_db - ug > 2 * gs) | (lg - r.gain_db > 2 * gs)
              | (r.phase_deg - up > 2 * ps) | (lp - r.phase_deg > 2 * ps))
    return not bool(np.any(beyond[:-1] & beyond[1:]))


def equivalence_bound(base: freqresp.FrequencyResponse,
                      cand: freqresp.FrequencyResponse) -> float:
    """The pass probability of the optimal 95 % equivalence test at the hardest point of
    the band, for a true difference of zero with this pair's random error."""
    r = response_ratio(base, cand, coherence_threshold=0.6, band=BAND)
    if r.omega.size == 0:
        return 0.0
    z = stats.norm.ppf(CONFIDENCE)
    ug, lg, up, lp = muad_envelopes(r.omega)
    best = 1.0
    for s, lo, hi in ((r.gain_sigma_db, lg, ug), (r.phase_sigma_deg, lp, up)):
        s = np.where(np.isfinite(s) & (s > 0), s, np.inf)
        with np.errstate(invalid="ignore", divide="ignore"):
            p = stats.norm.cdf((hi - z * s) / s) - stats.norm.cdf((lo + z * s) / s)
        best = min(best, float(np.nanmin(np.clip(p, 0.0, 1.0))))
    return best


def one_run(args: tuple[Case, int]) -> tuple[Case, str, bool, float]:
    warnings.simplefilter("ignore")  # scipy's BadCoefficients on the gust filter's zeros
    case, i = args
    delay = 0.0
    gain = 1.0
    if case.truth.startswith("gain"):
        gain = 10 ** (1.2 * NARROWEST_GAIN_DB / 20.0)
    elif case.truth != "none":
        delay = added_delay_s(float(case.truth))
    seed = 1000 * i + zlib.crc32(repr(case).encode()) % 997
    out = "col_pos" if case.record == "column" else "q"
    hist_b = fly(seed, case.record, case.noise, case.sweeps, 0.0, 1.0)
    hist_c = fly(seed + 500_000, case.record, case.noise, case.sweeps, delay, gain)
    if case.record == "column" and delay:
        # a column delay: the candidate's column lags; shift its recorded position
        n = round(delay * FS_HZ)
        pos = hist_c["col_pos"]
        ch = dict(hist_c.channels)
        ch["col_pos"] = Channel("col_pos", np.concatenate([np.full(n, pos[0]), pos[:-n]]))
        hist_c = replace(hist_c, channels=ch)
    fb = freqresp.identify(hist_b, "col_force", out, omega=GRID, name="baseline")
    fc = freqresp.identify(hist_c, "col_force", out, omega=GRID, name="candidate")
    c = compare(id="oc", kind="redesign_transparency", baseline=Side("b", fb),
                candidate=Side("c", fc), tolerances=Tolerances(band=BAND),
                confidence=CONFIDENCE)
    return case, c.verdict, old_rule_passes(fb, fc), equivalence_bound(fb, fc)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=12, help="Monte Carlo runs per case")
    ap.add_argument("--jobs", type=int, default=2, help="worker processes")
    ap.add_argument("--scheduler", metavar="ADDRESS",
                    help="run the Monte Carlo on the Dask cluster at ADDRESS instead")
    ap.add_argument("--only", nargs="*", default=(), metavar="WORD",
                    help="run only the cases whose record, noise or truth is one of these")
    args = ap.parse_args()
    cases = [Case(rec, noise, sweeps, truth)
             for rec in ("column", "end-to-end")
             for noise in ("low", "shipped", "high")
             for sweeps in (2, 1)
             for truth in ("none", "0.8", "1.2", "3.0", "gain 1.2")]
    for word in args.only:
        cases = [c for c in cases if word in (c.record, c.noise, c.truth)]
    work = [(c, i) for c in cases for i in range(args.runs)]
    t0 = time.perf_counter()
    if args.scheduler:
        from distributed import Client

        with Client(args.scheduler) as client:
            results = client.gather(client.map(one_run, work, pure=False))
    else:
        with ProcessPoolExecutor(max_workers=args.jobs) as pool:
            results = list(pool.map(one_run, work, chunksize=4))
    elapsed = time.perf_counter() - t0
    print(f"verdict operating characteristics: {args.runs} runs per case, {len(work)} runs, "
          f"{elapsed:.0f} s; band {BAND[0]:g}-{BAND[1]:g} rad/s, confidence "
          f"{100 * CONFIDENCE:g} %")
    print(f"added delays: 0.8 -> {added_delay_s(0.8) * 1000:.0f} ms, 1.2 -> "
          f"{added_delay_s(1.2) * 1000:.0f} ms, 3.0 -> {added_delay_s(3.0) * 1000:.0f} ms; "
          f"gain 1.2 -> {1.2 * NARROWEST_GAIN_DB:.2f} dB")
    print(f"{'record':11s} {'noise':8s} {'sweeps':>6s} {'truth':>8s} {'pass':>6s} {'fail':>6s} "
          f"{'inconc':>6s} {'old pass':>8s} {'bound':>6s}")
    worst_false_pass = 0.0
    for case in cases:
        got = [r for r in results if r[0] == case]
        n = len(got)
        frac = {k: sum(r[1] == k for r in got) / n for k in ("pass", "fail", "inconclusive")}
        old = sum(r[2] for r in got) / n
        bound = float(np.median([r[3] for r in got])) if case.truth == "none" else math.nan
        if case.truth in ("1.2", "3.0", "gain 1.2"):
            worst_false_pass = max(worst_false_pass, frac["pass"])
        b = f"{bound:6.2f}" if math.isfinite(bound) else f"{'':6s}"
        print(f"{case.record:11s} {case.noise:8s} {case.sweeps:6d} {case.truth:>8s} "
              f"{frac['pass']:6.2f} {frac['fail']:6.2f} {frac['inconclusive']:6.2f} "
              f"{old:8.2f} {b}")
    print(f"largest pass fraction with the true difference outside the envelope: "
          f"{worst_false_pass:.2f} (goal <= 0.05)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
