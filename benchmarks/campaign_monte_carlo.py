"""Monte Carlo of the example campaigns over generator seeds: where the tests' tolerances
come from.

    python benchmarks/campaign_monte_carlo.py [CAMPAIGN ...] [--seeds N] [--jobs J]
                                              [--json PATH]

For each realisation k = 1..N every record of the campaign is simulated again by the
example generator (``examples/sweepgen``) with its seed replaced by ``seed + 7919 k`` (same
aircraft, pilot plan, turbulence and sensors; another pilot, gust and noise draw), written
to a temporary campaign tree, and the campaign's own spec (``specs/<campaign>.yaml``) is
run on it (no report). The spec's event times (phugoid release and end, segments) are
moved with the record's events: each keeps its offset from the nearest event boundary of
the committed record. Every probe below compares an identified value with the generating
truth of that realisation (``truth.yaml`` of the regenerated record, independent of
fqcheck): error = estimate - truth (absolute) or estimate / truth - 1 (relative).

Printed per probe and record: mean (the bias), sample sd, largest |error| over the N
realisations, the committed record's own error, and ``tol = |mean| + 3 sd``; and the
largest tol over the records, which is what a test states. Also the coverage of the stated standard
errors: how often |estimate - truth| <= 2 stderr (0.95 if they are right). For Levels and
flags: how often the run's Level equals the truth Level, how often a fit is flagged. The default
run (2 seeds, all campaigns) takes a few minutes on one core; the tests' tolerances
quote ``--seeds 20``. The machine is shared: no timing is taken from it.
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import json
import math
import sys
import tempfile
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
for _p in (ROOT, ROOT / "examples"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

from sweepgen.campaigns import campaigns  # noqa: E402
from sweepgen.writer import time_decimals, write_csv  # noqa: E402

from fqcheck import pipeline  # noqa: E402
from fqcheck.report.results import Results  # noqa: E402

SEED_STEP = 7919
# quantity, record, estimate, truth, 'rel'|'abs', the estimate's stated 1-sigma (NaN: none)
Probe = tuple[str, str, float, float, str, float]
Flag = tuple[str, str, bool]  # what, record, value


# --- reading results ------------------------------------------------------------------
def _param(res: Results, fit: str, name: str) -> Any:
    p = res.fits[fit].params
    bare = name.rsplit(".", 1)[-1]
    for n in (name, bare):  # a shared parameter (share: [tau]) has the bare name
        if n in p:
            return p[n]
    (full,) = [n for n in p if n.rsplit(".", 1)[-1] == bare]
    return p[full]


def param(res: Results, fit: str, name: str) -> float:
    """A fit parameter by full or bare name (the one per-response parameter of that name)."""
    return float(_param(res, fit, name).value)


def probe(q: str, rec: str, res: Results, fit: str, name: str, truth: float, kind: str
          ) -> Probe:
    """A fit parameter against its truth, with its stated standard error."""
    p = _param(res, fit, name)
    return (q, rec, float(p.value), float(truth), kind, float(p.stderr))


def check(res: Results, cid: str) -> Any:
    return next(v for v in res.checks if v.id == cid)


def flagged(res: Results, fit: str) -> bool:
    """The fit says the data do not resolve something: ill-posed, a parameter at a bound,
    or a pair of parameters correlated beyond 0.95."""
    f = res.fits[fit]
    return f.ill_posed or any("at its" in w and "bound" in w for w in f.warnings) or any(
        "highly correlated" in w for w in f.warnings)


# --- probes per campaign ----------------------------------------------------------------
def _sp_probes(res: Results, fit: str, q: str, rec: str, t: dict[str, Any]) -> list[Probe]:
    a = t["airframe"]
    return [probe("omega_sp", rec, res, fit, "omega_sp", a["omega_sp"], "rel"),
            probe("zeta_sp", rec, res, fit, "zeta_sp", a["zeta_sp"], "abs"),
            probe("inv_T_theta2", rec, res, fit, f"{q}.inv_T_theta2", a["inv_T_theta2"], "rel"),
            probe("inv_T_theta1", rec, res, fit, f"{q}.inv_T_theta1", a["inv_T_theta1"], "abs"),
            probe("tau_airframe", rec, res, fit, f"{q}.tau", a["tau_s"], "abs"),
            probe("omega_ph", rec, res, fit, "omega_ph", a["omega_ph"], "rel"),
            probe("zeta_ph", rec, res, fit, "zeta_ph", a["zeta_ph"], "abs")]


def _e2e_probes(res: Results, fit: str, rec: str, t: dict[str, Any]) -> list[Probe]:
    e = t["end_to_end_q_col_force_equivalent"]
    return [probe("e2e_omega_sp", rec, res, fit, "omega_sp", e["omega_sp"], "rel"),
            probe("e2e_zeta_sp", rec, res, fit, "zeta_sp", e["zeta_sp"], "abs"),
            probe("tau_e", rec, res, fit, "tau", e["tau_s"], "abs")]


def _value(res: Results, cid: str, name: str) -> tuple[float, float]:
    v = check(res, cid)
    se = (v.details.get("value_stderrs") or {}).get(name, math.nan)
    return float(v.values[name]), float(se)


def _cap_probes(res: Results, cid: str, rec: str, t: dict[str, Any]) -> list[Probe]:
    a = t["airframe"]
    cap, n_alpha = _value(res, cid, "cap"), _value(res, cid, "n_alpha")
    return [("CAP", rec, cap[0], a["CAP"], "rel", cap[1]),
            ("n_alpha", rec, n_alpha[0], a["n_alpha_g_per_rad"], "rel", n_alpha[1])]


def unresolved(res: Results, fit: str, name: str) -> bool:
    """The fit says a parameter is not resolved: at a bound, or stderr >= |value|."""
    p = _param(res, fit, name)
    return bool(p.at_bound or not math.isfinite(p.stderr) or p.stderr >= abs(p.value))


def probes_717_certification(res: Results, truth: dict[str, Any]
                             ) -> tuple[list[Probe], list[Flag]]:
    out: list[Probe] = []
    flags: list[Flag] = []
    for c, t in truth.items():
        if f"sp_{c}" not in res.fits:
            continue
        out += _sp_probes(res, f"sp_{c}", f"q_{c}", c, t)
        out += _e2e_probes(res, f"e2e_{c}", c, t)
        out += _cap_probes(res, f"cap_{c}", c, t)
        out.append(probe("inv_T_nz_rhp", c, res, f"sp_{c}", f"nz_{c}.inv_T_nz1",
                         t["airframe"]["inv_T_nz"][0], "rel"))
        bw = t["bandwidth_theta_col_force"]
        if any(v.id == f"bandwidth_{c}" for v in res.checks):
            v = check(res, f"bandwidth_{c}").values
            out += [("omega_bw_phase", c, v["omega_bw_phase"], bw["omega_BW_phase"], "rel",
                     math.nan),
                    ("omega_180", c, v["omega_180"], bw["omega_180"], "rel", math.nan),
                    ("tau_p", c, v["tau_p"], bw["tau_p_s"], "abs", math.nan)]
        exp = t["expected_levels"]
        flags += [("level CAP = truth", c, check(res, f"cap_{c}").level
                   == max(exp["CAP"], exp["zeta_sp"])),
                  ("level zeta_sp = truth", c, check(res, f"zeta_sp_{c}").level == exp["zeta_sp"]),
                  ("level delay = truth", c, check(res, f"delay_{c}").level
                   == exp["equivalent_delay"]),
                  ("sp fit flagged", c, flagged(res, f"sp_{c}")),
                  ("1/T_theta1 unresolved", c, unresolved(res, f"sp_{c}", f"q_{c}.inv_T_theta1"))]
    return out, flags


def _cap_e2e(res: Results, cid: str, rec: str, t: dict[str, Any]) -> list[Probe]:
    """CAP of an end-to-end equivalent system: truth = equivalent omega_sp^2 / (n/alpha)."""
    a, e = t["airframe"], t["end_to_end_q_col_force_equivalent"]
    cap, n_alpha = _value(res, cid, "cap"), _value(res, cid, "n_alpha")
    return [("CAP_e2e", rec, cap[0], e["omega_sp"] ** 2 / a["n_alpha_g_per_rad"], "rel", cap[1]),
            ("n_alpha", rec, n_alpha[0], a["n_alpha_g_per_rad"], "rel", n_alpha[1])]


def probes_md11_md10_str(res: Results, truth: dict[str, Any]
                         ) -> tuple[list[Probe], list[Flag]]:
    out: list[Probe] = []
    flags: list[Flag] = []
    for fit, rec in (("md11", "md11_lase"), ("md10", "md10")):
        t = truth[rec]
        out += _sp_probes(res, f"sp_{fit}", f"qx_{fit}", rec, t)
        out += _e2e_probes(res, fit, rec, t)
        out += _cap_e2e(res, f"cap:{fit}", rec, t)
        bw = t["bandwidth_theta_col_force"]
        v = check(res, f"bandwidth:theta_{fit}").values
        out += [("omega_bw_phase", rec, v["omega_bw_phase"], bw["omega_BW_phase"], "rel",
                 math.nan), ("tau_p", rec, v["tau_p"], bw["tau_p_s"], "abs", math.nan)]
        flags += [("sp fit flagged", rec, flagged(res, f"sp_{fit}")),
                  ("1/T_theta1 unresolved", rec,
                   unresolved(res, f"sp_{fit}", f"qx_{fit}.inv_T_theta1"))]
    by = {c.id: c for c in res.comparisons}
    lv = {v.id: v.level for v in res.checks}
    flags += [("str_pitch_rate inside MUAD", "both", bool(by["str_pitch_rate"].inside_muad)),
              ("delay Level 2 on both", "both", lv["equivalent_time_delay:md11"] == 2
               and lv["equivalent_time_delay:md10"] == 2),
              ("CAP Level equal", "both", lv["cap:md11"] == lv["cap:md10"]),
              ("str_pitch_rate passes", "both", by["str_pitch_rate"].verdict == "pass"),
              ("str_attitude_bandwidth passes", "both",
               by["str_attitude_bandwidth"].verdict == "pass")]
    return out, flags


def probes_717_column(res: Results, truth: dict[str, Any]) -> tuple[list[Probe], list[Flag]]:
    out: list[Probe] = []
    flags: list[Flag] = []
    for rec, t in truth.items():
        f = t["feel"]
        out += [probe("feel_omega", rec, res, f"col_{rec}", "omega", f["omega"], "rel"),
                probe("feel_zeta", rec, res, f"col_{rec}", "zeta", f["zeta"], "abs")]
        out += _sp_probes(res, f"sp_{rec}", f"qx_{rec}", rec, t)
        out += _e2e_probes(res, f"q_{rec}", rec, t)
        flags += [("sp fit flagged", rec, flagged(res, f"sp_{rec}")),
                  ("1/T_theta1 unresolved", rec,
                   unresolved(res, f"sp_{rec}", f"qx_{rec}.inv_T_theta1"))]
    by = {c.id: c for c in res.comparisons}
    for c in ("climb", "cruise", "approach"):
        flags += [(f"column_{c} passes", c, by[f"column_{c}"].verdict == "pass"),
                  (f"end_to_end_{c} inside MUAD", c, bool(by[f"end_to_end_{c}"].inside_muad)),
                  (f"end_to_end_{c} passes", c, by[f"end_to_end_{c}"].verdict == "pass")]
    return out, flags


def probes_md11_bare_airframe(res: Results, truth: dict[str, Any]
                              ) -> tuple[list[Probe], list[Flag]]:
    t = truth["sweeps_and_phugoid"]
    a = t["airframe"]
    rec = "flight"
    out: list[Probe] = [
        probe("omega_sp", rec, res, "flight", "omega_sp", a["omega_sp"], "rel"),
        probe("zeta_sp", rec, res, "flight", "zeta_sp", a["zeta_sp"], "abs"),
        probe("inv_T_theta2", rec, res, "flight", "q_flight.inv_T_theta2", a["inv_T_theta2"],
              "rel"),
        probe("inv_T_theta1", rec, res, "flight", "q_flight.inv_T_theta1", a["inv_T_theta1"],
              "abs"),
        probe("omega_ph", rec, res, "flight", "omega_ph", a["omega_ph"], "rel"),
        probe("zeta_ph", rec, res, "flight", "zeta_ph", a["zeta_ph"], "abs"),
        probe("inv_T_nz_rhp", rec, res, "flight", "nz_flight.inv_T_nz1", a["inv_T_nz"][0],
              "abs"),
        probe("inv_T_nz_lhp", rec, res, "flight", "nz_flight.inv_T_nz4", a["inv_T_nz"][3],
              "abs"),
        probe("model_omega_sp", "model", res, "model", "omega_sp", a["omega_sp"], "rel"),
        probe("model_zeta_sp", "model", res, "model", "zeta_sp", a["zeta_sp"], "abs"),
        probe("model_inv_T_nz_rhp", "model", res, "model", "nz_sim.inv_T_nz1",
              a["inv_T_nz"][0], "abs"),
    ]
    by = {c.id: c for c in res.comparisons}
    flags: list[Flag] = [("flight fit flagged", rec, flagged(res, "flight")),
                         ("1/T_theta1 unresolved", rec,
                          unresolved(res, "flight", "q_flight.inv_T_theta1")),
                         ("model_vs_flight inside MUAD", rec,
                          bool(by["model_vs_flight"].inside_muad)),
                         ("model_vs_flight passes", rec, by["model_vs_flight"].verdict == "pass")]
    return out, flags


PROBES: dict[str, Callable[[Results, dict[str, Any]], tuple[list[Probe], list[Flag]]]] = {
    "717_certification": probes_717_certification,
    "717_column": probes_717_column,
    "md11_md10_str": probes_md11_md10_str,
    "md11_bare_airframe": probes_md11_bare_airframe,
}


# --- one realisation ------------------------------------------------------------------
def _anchors(events: Iterable[dict[str, Any]], end_s: float) -> list[tuple[str, float]]:
    out = [("record_end", end_s)]
    for e in events:
        if e["event"] == "trim":
            continue
        out += [(f"{e['event']}.{k}", float(e[k])) for k in ("start_s", "release_s", "end_s")
                if k in e]
    return out


def _move(v: float, old: list[tuple[str, float]], new: dict[str, float]) -> float:
    name, at = min(old, key=lambda a: abs(a[1] - v))
    return round(v - at + new[name], 2)


def moved_spec(spec: dict[str, Any], campaign: str, committed: dict[str, Any],
               fresh: dict[str, Any]) -> dict[str, Any]:
    """The spec with every dataset's segments and every phugoid's times moved with the
    record's events (committed record -> this realisation)."""
    s = copy.deepcopy(spec)

    def record_of(ds_id: str) -> str | None:
        f = s["datasets"][ds_id].get("file")
        return Path(f).stem if f else None

    def anchors(rec: str, src: dict[str, Any]) -> list[tuple[str, float]]:
        return _anchors(src[rec]["events"], src[rec]["length_s"])

    for ds_id, ds in s["datasets"].items():
        rec = record_of(ds_id)
        if rec is None or "segments" not in ds:
            continue
        old, new = anchors(rec, committed), dict(anchors(rec, fresh))
        ds["segments"] = [[_move(a, old, new), _move(b, old, new)] for a, b in ds["segments"]]
    for ph in (s.get("phugoid") or {}).values():
        rec = record_of(ph["dataset"])
        assert rec is not None
        old, new = anchors(rec, committed), dict(anchors(rec, fresh))
        for k in ("release", "end"):
            if ph.get(k) is not None:
                ph[k] = _move(float(ph[k]), old, new)
    return s


def realisation(campaign: str, k: int, spec_path: Path | None = None,
                cache: Path | None = None) -> dict[str, Any]:
    """Simulate realisation k (k = 0: the committed seeds), run the spec, return probes.

    ``spec_path``: another spec to run instead of ``specs/<campaign>.yaml`` (data paths as
    in it, ``../examples/<campaign>/<record>.csv``); ``cache``: keep the simulated records
    there and reuse them (a realisation is fixed by campaign and k)."""
    spec = yaml.safe_load((spec_path or ROOT / "specs" / f"{campaign}.yaml").read_text())
    committed = {name: {**r, "length_s": _length(ROOT / "examples" / campaign / r["file"])}
                 for name, r in yaml.safe_load((ROOT / "examples" / campaign / "truth.yaml")
                                               .read_text())["records"].items()}
    with tempfile.TemporaryDirectory() as tmp:
        tree = Path(tmp) if cache is None else cache / campaign / str(k)
        data = tree / "examples" / campaign
        truth_file = data / "truth.json"
        if truth_file.exists():
            truth = json.loads(truth_file.read_text())
        else:
            truth = _simulate(campaign, k, data)
            truth_file.write_text(json.dumps(truth))
        sp = Path(tmp) / "specs" / f"{campaign}.yaml"
        sp.parent.mkdir()
        moved = moved_spec(spec, campaign, committed, truth)
        for ds in moved["datasets"].values():
            if "file" in ds:
                ds["file"] = str(data / Path(ds["file"]).name)
        moved["allow_outside_paths"] = True
        sp.write_text(yaml.safe_dump(moved, sort_keys=False))
        res = pipeline.run(pipeline.load(sp))
    probes, flags = PROBES[campaign](res, truth)
    return {"k": k, "probes": probes, "flags": flags}


def _simulate(campaign: str, k: int, data: Path) -> dict[str, Any]:
    """Write realisation k of every record of the campaign into ``data``; its truth."""
    c = campaigns()[campaign]
    data.mkdir(parents=True, exist_ok=True)
    recs = [dataclasses.replace(r, seed=r.seed + SEED_STEP * k)  # type: ignore[type-var]
            for r in c.records()]
    built = [c.build(r) for r in recs]
    c.tables(recs, built)  # adds derived truth (expected levels)
    truth: dict[str, Any] = {}
    for r, b in zip(recs, built, strict=True):
        name = r.name  # type: ignore[attr-defined]
        write_csv(data / f"{name}.csv", b.columns, time_decimals(r.sample_hz))  # type: ignore[attr-defined]
        truth[name] = {**b.truth, "length_s": float(b.columns["time"][-1])}
    return json.loads(json.dumps(truth, default=float))


def _length(csv: Path) -> float:
    last = csv.read_text().rstrip("\n").rsplit("\n", 1)[-1]
    return float(last.split(",", 1)[0])


# --- summary --------------------------------------------------------------------------
def error(est: float, truth: float, kind: str) -> float:
    return est / truth - 1.0 if kind == "rel" else est - truth


def summarise(runs: Sequence[dict[str, Any]]) -> dict[str, Any]:
    committed = next((r for r in runs if r["k"] == 0), None)
    others = [r for r in runs if r["k"] != 0]
    errs: dict[tuple[str, str], list[float]] = {}
    kinds: dict[str, str] = {}
    cover: dict[tuple[str, str], list[float]] = {}
    for r in others:
        for q, rec, est, tr, kind, se in r["probes"]:
            errs.setdefault((q, rec), []).append(error(est, tr, kind))
            kinds[q] = kind
            if math.isfinite(se) and se > 0:  # the stated 2-sigma interval holds the truth?
                cover.setdefault((q, rec), []).append(float(abs(est - tr) <= 2 * se))
    own = {(q, rec): error(est, tr, kind) for q, rec, est, tr, kind, _ in
           (committed["probes"] if committed else [])}
    rows = []
    for (q, rec), e in errs.items():
        a = np.asarray(e)
        sd = float(np.std(a, ddof=1)) if a.size > 1 else math.nan
        rows.append({"quantity": q, "record": rec, "kind": kinds[q], "n": int(a.size),
                     "mean": float(a.mean()), "sd": sd, "max_abs": float(np.max(np.abs(a))),
                     "committed": own.get((q, rec)), "tol": abs(float(a.mean())) + 3 * sd,
                     "coverage_2sigma": (float(np.mean(cover[(q, rec)]))
                                         if (q, rec) in cover else None)})
    flags: dict[tuple[str, str], list[bool]] = {}
    for r in others:
        for what, rec, v in r["flags"]:
            flags.setdefault((what, rec), []).append(bool(v))
    own_f = {(w, rec): v for w, rec, v in (committed["flags"] if committed else [])}
    frows = [{"flag": w, "record": rec, "fraction": float(np.mean(v)), "n": len(v),
              "committed": own_f.get((w, rec))} for (w, rec), v in flags.items()]
    return {"rows": rows, "flags": frows}


def print_summary(campaign: str, s: dict[str, Any]) -> None:
    print(f"\n== {campaign}: errors against the generating truth "
          f"(rel: fraction, abs: units of the quantity)")
    print(f"{'quantity':16s} {'record':16s} {'kind':4s} {'n':>3s} {'mean':>9s} {'sd':>9s} "
          f"{'max|e|':>9s} {'committed':>10s} {'|mean|+3sd':>10s} {'2sd cover':>9s}")
    worst: dict[str, float] = {}
    cov = "coverage_2sigma"
    for r in s["rows"]:
        c = r["committed"]
        print(f"{r['quantity']:16s} {r['record']:16s} {r['kind']:4s} {r['n']:3d} "
              f"{r['mean']:+9.4f} {r['sd']:9.4f} {r['max_abs']:9.4f} "
              f"{(f'{c:+10.4f}' if c is not None else '         -')} {r['tol']:10.4f} "
              f"{(f'{r[cov]:9.2f}' if r[cov] is not None else '        -')}")
        if math.isfinite(r["tol"]):
            worst[r["quantity"]] = max(worst.get(r["quantity"], 0.0), r["tol"])
    print("largest |mean| + 3 sd over the records: " + ", ".join(
        f"{q} {v:.4f}" for q, v in worst.items()))
    for f in s["flags"]:
        print(f"  {f['flag']:24s} {f['record']:16s} {f['fraction']:.2f} of {f['n']}"
              f" (committed: {f['committed']})")


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    p.add_argument("campaign", nargs="*", help=f"any of {', '.join(PROBES)} (default: all)")
    p.add_argument("--seeds", type=int, default=2, help="realisations besides the committed")
    p.add_argument("--jobs", type=int, default=1, help="worker processes")
    p.add_argument("--json", type=Path, help="write the summaries here")
    p.add_argument("--spec", type=Path, help="run this spec instead of specs/<campaign>.yaml "
                   "(one campaign; for trying a variant on the same realisations)")
    p.add_argument("--cache", type=Path, help="keep the simulated records here and reuse them")
    a = p.parse_args(argv)
    names = a.campaign or list(PROBES)
    if a.spec is not None and len(names) != 1:
        p.error("--spec needs exactly one campaign")
    out: dict[str, Any] = {}
    for name in names:
        ks = list(range(0, a.seeds + 1))
        args = ([name] * len(ks), ks, [a.spec] * len(ks), [a.cache] * len(ks))
        if a.jobs > 1:
            with ProcessPoolExecutor(a.jobs) as ex:
                runs = list(ex.map(realisation, *args))
        else:
            runs = [realisation(*x) for x in zip(*args, strict=True)]
        out[name] = summarise(runs)
        print_summary(name, out[name])
    if a.json:
        a.json.write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
