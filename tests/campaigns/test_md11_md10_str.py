"""specs/md11_md10_str.yaml (same type rating) against the generating truth and its golden
file; and the same_type_rating argument on records of our own: one aircraft flown twice
with different noise (no perceptible difference) and with a 15 % higher short-period
frequency (a difference, naming omega_sp and CAP).

Each aircraft's phugoid comes from its own pull-and-release and its pitch zeros from its own
q + nz fit; nothing is fixed at a truth value. Tolerances:
``python benchmarks/campaign_monte_carlo.py md11_md10_str --seeds 20`` (committed records
excluded): bias b and sd s of the error over 20 other realisations of each record,
tol = |b| + 3 s rounded up, the worse of the two aircraft (MC below).
"""

from pathlib import Path

import numpy as np
import pytest

from fqcheck import pipeline
from fqcheck.data.models import TransferFunctionModel
from tests.campaigns.campaign_helpers import (
    GOLDEN_DROP,
    GOLDEN_TOLERANCES,
    assert_pdf,
    comparison,
    run_campaign,
    truth,
)
from tests.golden import check_golden

MC: dict[str, tuple[float, float]] = {
    "omega_sp": (0.02850, 0.05356),  # md10
    "zeta_sp": (0.02659, 0.01828),  # md11_lase
    "inv_T_theta2": (0.08291, 0.18898),  # md10
    "omega_ph": (0.00376, 0.00618),  # md10
    "zeta_ph": (0.00022, 0.00706),  # md11_lase
    "e2e_omega_sp": (0.02248, 0.05218),  # md10
    "e2e_zeta_sp": (0.01433, 0.01639),  # md11_lase
    "tau_e": (-0.00130, 0.00225),  # md10
    "CAP_e2e": (-0.01888, 0.08362),  # md10
    "n_alpha": (0.08291, 0.18898),  # md10
    "omega_bw_phase": (0.01446, 0.02033),  # md11_lase
    "tau_p": (-0.00018, 0.00571),  # md10
}
TOL: dict[str, float] = {
    "omega_sp": 0.19,
    "zeta_sp": 0.082,
    "inv_T_theta2": 0.65,
    "omega_ph": 0.023,
    "zeta_ph": 0.022,
    "e2e_omega_sp": 0.18,
    "e2e_zeta_sp": 0.064,
    "tau_e": 0.0081,
    "CAP_e2e": 0.27,
    "n_alpha": 0.65,
    "omega_bw_phase": 0.076,
    "tau_p": 0.018,
}
REL = {"omega_sp", "inv_T_theta2", "e2e_omega_sp", "CAP_e2e", "n_alpha", "omega_ph",
       "omega_bw_phase"}
AIRCRAFT = (("md11", "md11_lase"), ("md10", "md10"))


def _close(est, tr, q):
    err = est / tr - 1.0 if q in REL else est - tr
    return abs(err) <= TOL[q]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return run_campaign("md11_md10_str", tmp_path_factory.mktemp("str") / "report")


def _p(results, fit):
    return {k: p["value"] for k, p in results["fits"][fit]["params"].items()}


def test_writes_pdf(run):
    assert_pdf(run[1])


@pytest.mark.parametrize("fit, record", AIRCRAFT)
def test_fits_match_truth(run, fit, record):
    t = truth("md11_md10_str")["records"][record]
    a, e = t["airframe"], t["end_to_end_q_col_force_equivalent"]
    sp, e2e = _p(run[0], f"sp_{fit}"), _p(run[0], fit)
    checks = {c["id"]: c for c in run[0]["checks"]}
    cap = checks[f"cap:{fit}"]["values"]
    bw = t["bandwidth_theta_col_force"]
    got = {
        "omega_sp": (sp["omega_sp"], a["omega_sp"]),
        "zeta_sp": (sp["zeta_sp"], a["zeta_sp"]),
        "inv_T_theta2": (sp[f"qx_{fit}.inv_T_theta2"], a["inv_T_theta2"]),
        "omega_ph": (sp["omega_ph"], a["omega_ph"]),
        "zeta_ph": (sp["zeta_ph"], a["zeta_ph"]),
        "e2e_omega_sp": (e2e["omega_sp"], e["omega_sp"]),
        "e2e_zeta_sp": (e2e["zeta_sp"], e["zeta_sp"]),
        "tau_e": (e2e["tau"], e["tau_s"]),
        # CAP of the end-to-end equivalent system: its omega_sp with the airframe's n/alpha
        "CAP_e2e": (cap["cap"], e["omega_sp"] ** 2 / a["n_alpha_g_per_rad"]),
        "n_alpha": (cap["n_alpha"], a["n_alpha_g_per_rad"]),
        "omega_bw_phase": (checks[f"bandwidth:theta_{fit}"]["values"]["omega_bw_phase"],
                           bw["omega_BW_phase"]),
        "tau_p": (checks[f"bandwidth:theta_{fit}"]["values"]["tau_p"], bw["tau_p_s"]),
    }
    bad = {q: v for q, v in got.items() if not _close(*v, q)}
    assert bad == {}, f"outside the Monte-Carlo tolerance ({record}): {bad}"
    params = run[0]["fits"][fit]["params"]
    assert params["inv_T_theta2"]["source"] == f"fits.sp_{fit}.inv_T_theta2"
    assert params["omega_ph"]["source"] == f"phugoid.{fit}.omega"


def test_levels_are_the_truths(run):
    """The equivalent delays (truth 0.17 s) are Level 2 on both aircraft (20 of 20 in the
    Monte Carlo). No source gives Category C bandwidth regions, so the bandwidth checks are
    not evaluated (no Level). CAP: the end-to-end truth 0.151 / 0.154 lies below the
    Category C Level 1 floor 0.16, inside the fit's uncertainty: the Level range must hold
    the truth's Level 2 on both aircraft."""
    checks = {ch["id"]: ch for ch in run[0]["checks"]}
    for fit, _ in AIRCRAFT:
        assert checks[f"equivalent_time_delay:{fit}"]["level"] == 2
        assert checks[f"bandwidth:theta_{fit}"]["level"] is None
        cap = checks[f"cap:{fit}"]
        lo, hi = cap["level_range"]
        assert lo <= 2 <= hi


def test_almost_identical(run):
    """Seed: "almost identical flying qualities". In truth the two differ by LASE's small
    pitch damper only (truth.yaml): never shown false (no part of either comparison fails);
    on these records (turbulence, one pass each) the random error of q (~0.4 dB) cannot show
    the ratio inside the 1.3 dB envelope at 95 %, so inconclusive, with the record length
    that would; the CAP Level reads the same on both."""
    for cid in ("str_pitch_rate", "str_attitude_bandwidth"):
        c = comparison(run[0], cid)
        assert c["verdict"] == "inconclusive", cid
        assert all(p["outcome"] != "fail" for p in c["components"]), cid
    c = comparison(run[0], "str_pitch_rate")
    assert "record length" in c["resolve"]
    levels = {ch["id"]: (ch["level"], ch["level_range"]) for ch in run[0]["checks"]}
    assert levels["cap:md11"] == levels["cap:md10"]


def test_golden(run):
    check_golden(run[0], "campaign_md11_md10_str", GOLDEN_TOLERANCES, drop=GOLDEN_DROP)


def test_the_tolerances_are_the_monte_carlo_figures():
    for q, (b, s) in MC.items():
        assert abs(b) + 3 * s - 1e-4 <= TOL[q] <= 1.1 * (abs(b) + 3 * s) + 1e-3


# --- same_type_rating on records of our own ------------------------------------------------

FS_HZ = 50.0
OWN = {"K": 0.2, "inv_T_theta1": 0.03, "inv_T_theta2": 0.79, "omega_ph": 0.1,
       "zeta_ph": 0.07, "omega_sp": 1.3, "zeta_sp": 0.62, "tau": 0.16}


def _q_over_f(omega_sp: float) -> TransferFunctionModel:
    a = OWN
    num = a["K"] * np.polymul([1.0, 0.0], np.polymul([1.0, a["inv_T_theta1"]],
                                                     [1.0, a["inv_T_theta2"]]))
    den = np.polymul([1.0, 2 * a["zeta_ph"] * a["omega_ph"], a["omega_ph"] ** 2],
                     [1.0, 2 * a["zeta_sp"] * omega_sp, omega_sp**2])
    return TransferFunctionModel(tuple(num), tuple(den), a["tau"])


def _record(path: Path, omega_sp: float, seed: int) -> None:
    """Four exponential sweeps 0.3-12 rad/s (120 s each) with hand remnant; q with sensor
    noise. Four, not one: at 95 % simultaneous confidence the few averages of a single
    sweep leave the envelope claim inconclusive (docs/statistics.md)."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 490.0, 1.0 / FS_HZ)
    w0, w1, T = 0.3, 12.0, 120.0
    tt = np.mod(np.clip(t - 5.0, 0.0, 4 * T), T)
    phase = w0 * T / np.log(w1 / w0) * (np.exp(tt / T * np.log(w1 / w0)) - 1.0)
    active = (t >= 5.0) & (t <= 5.0 + 4 * T)
    force = np.where(active, 10.0 * np.sin(phase), 0.0)
    force += np.convolve(rng.normal(0, 0.5, t.size), np.ones(10) / 10, mode="same")
    q = _q_over_f(omega_sp).simulate(t, force)
    q += rng.normal(0.0, 0.05, t.size)
    np.savetxt(path, np.column_stack([t, force, q]), delimiter=",", header="time,Fcc,q",
               comments="", fmt="%.6g")


def _spec(tmp: Path, a: str, b: str) -> Path:
    # the records are this test's own known system: its design values are what it fixes
    fixed = {k: OWN[k] for k in ("inv_T_theta1", "inv_T_theta2", "omega_ph", "zeta_ph")}
    text = f"""
fqcheck: 1
title: same type rating on synthetic records
settings: {{category: C, cost: {{convention: seed}}}}
datasets:
  a: {{file: {a}, sample_rate_hz: 50, channels: {{Fcc: {{column: Fcc}}, q: {{column: q}}}},
      condition: {{V_tas_mps: 140.0}}}}
  b: {{file: {b}, sample_rate_hz: 50, channels: {{Fcc: {{column: Fcc}}, q: {{column: q}}}},
      condition: {{V_tas_mps: 140.0}}}}
responses:
  a: {{dataset: a, input: Fcc, output: q, omega: {{min: 0.2, max: 12}}}}
  b: {{dataset: b, input: Fcc, output: q, omega: {{min: 0.2, max: 12}}}}
fits:
  a: {{response: a, form: pitch_rate_4th, range: [0.3, 10], fixed: {fixed}}}
  b: {{response: b, form: pitch_rate_4th, range: [0.3, 10], fixed: {fixed}}}
checks:
  - {{criterion: cap, fit: a}}
  - {{criterion: cap, fit: b}}
  - {{criterion: equivalent_time_delay, fit: a}}
  - {{criterion: equivalent_time_delay, fit: b}}
comparisons:
  - {{id: str, kind: same_type_rating, baseline: a, candidate: b,
      tolerances: {{param_rel: 0.10, criteria_rel: 0.20}}}}
"""
    path = tmp / "spec" / "str.yaml"
    path.parent.mkdir(exist_ok=True)
    path.write_text(text)
    return path


def _compare(tmp: Path, omega_sp_b: float):
    _record(tmp / "a.csv", OWN["omega_sp"], seed=1)
    _record(tmp / "b.csv", omega_sp_b, seed=2)  # different pilot remnant and sensor noise
    res = pipeline.run(pipeline.load(_spec(tmp, "../a.csv", "../b.csv")))
    return res, res.comparisons[0]


def test_same_aircraft_different_noise_no_perceptible_difference(tmp_path):
    res, c = _compare(tmp_path, OWN["omega_sp"])
    assert res.fits["a"].value("omega_sp") == pytest.approx(1.3, rel=0.02)
    assert c.verdict == "pass"
    assert c.reasons[0].startswith("Claim: no perceptible difference")
    assert c.details["summary"] == "no perceptible difference (shown)"
    assert c.inside_muad
    crit = {d["criterion"]: d for d in c.details["criteria"]}
    assert not crit["cap"]["level_changed"]


def test_fifteen_percent_short_period_change_is_a_difference(tmp_path):
    res, c = _compare(tmp_path, 1.15 * OWN["omega_sp"])
    assert res.fits["b"].value("omega_sp") == pytest.approx(1.495, rel=0.02)
    assert c.verdict == "fail"
    moved = {d.name: d for d in c.param_differences if d.significant}
    assert "omega_sp" in moved and moved["omega_sp"].difference > 0.15
    # 0.195 +/- 0.02 against the 0.13 allowed (10 %): shown beyond the tolerance
    assert moved["omega_sp"].outcome == "fail"
    assert "Decided by:" in c.reasons[0] and "parameters" in c.reasons[0]
    assert any(r.startswith("Criterion cap moved") for r in c.reasons)
    cap = next(d for d in c.details["criteria"] if d["criterion"] == "cap")
    v = {x["name"]: x for x in cap["values"]}
    # CAP ~ omega_sp^2: +32 %
    assert v["cap"]["candidate"] / v["cap"]["baseline"] == pytest.approx(1.15**2, rel=0.05)
    assert v["cap"]["significant"]
    # the overlay knows which checks belong to which side
    assert c.details["overlay"]["baseline"]["checks"] == ["cap:a", "equivalent_time_delay:a"]
    assert c.details["overlay"]["candidate"]["checks"] == ["cap:b", "equivalent_time_delay:b"]


def test_report_overlays_both_aircraft_on_the_criteria_charts(run):
    """Each side's CAP points on one chart per comparison, labelled by role. The bandwidth
    checks have no Level (no source gives Category C regions), so no bandwidth chart."""
    from pypdf import PdfReader

    text = "".join(p.extract_text() for p in PdfReader(run[1] / "report.pdf").pages)
    flat = " ".join(text.split())
    assert ("Comparison str_pitch_rate, baseline against candidate. Control anticipation "
            "parameter") in flat
    assert "Comparison str_attitude_bandwidth, baseline against candidate. Bandwidth" not in flat
    assert "baseline: md11" in text and "candidate: md10" in text  # the chart legends
    checks = {c["id"]: c for c in run[0]["checks"]}
    for side in ("md11", "md10"):
        bw = checks[f"bandwidth:theta_{side}"]
        assert bw["evaluated"] is False and "Category C" in bw["reason"]
        assert bw["values"]["omega_bw_phase"] > 0 and bw["values"]["tau_p"] > 0
