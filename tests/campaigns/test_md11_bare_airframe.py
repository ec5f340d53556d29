"""specs/md11_bare_airframe.yaml against the generating truth and its golden file.

The spec fixes only the phugoid from the pull-and-release (a reference), the delay at zero
(the bare airframe, synchronised data: the seed's choice) and nz's structural zero at s = 0.
Tolerances: ``python benchmarks/campaign_monte_carlo.py md11_bare_airframe --seeds 20``
(committed record excluded): bias b and sd s of the error over 20 other realisations,
tol = |b| + 3 s rounded up (MC below). The simulation model is the generating truth itself,
analysed like the flight data, so its tolerances measure the method alone.
"""

import pytest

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
    "omega_sp": (0.00853, 0.03348),  # flight
    "zeta_sp": (0.02392, 0.01270),  # flight
    "inv_T_theta2": (0.01863, 0.12942),  # flight
    "omega_ph": (-0.00716, 0.01345),  # flight
    "zeta_ph": (0.00119, 0.01411),  # flight
    "inv_T_nz_rhp": (0.10566, 2.92262),  # flight
    "inv_T_nz_lhp": (-0.78941, 2.04694),  # flight
    "model_omega_sp": (0.00091, 0.00275),  # model
    "model_zeta_sp": (0.03283, 0.00263),  # model
    "model_inv_T_nz_rhp": (-0.47878, 0.04361),  # model
}
TOL: dict[str, float] = {
    "omega_sp": 0.11,
    "zeta_sp": 0.063,
    "inv_T_theta2": 0.41,
    "omega_ph": 0.048,
    "zeta_ph": 0.044,
    "inv_T_nz_rhp": 8.9,
    "inv_T_nz_lhp": 7,
    "model_omega_sp": 0.0092,
    "model_zeta_sp": 0.041,
    "model_inv_T_nz_rhp": 0.61,
}
REL = {"omega_sp", "inv_T_theta2", "omega_ph", "model_omega_sp"}


def _close(est, tr, q):
    err = est / tr - 1.0 if q in REL else est - tr
    return abs(err) <= TOL[q]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return run_campaign("md11_bare_airframe", tmp_path_factory.mktemp("md11b") / "report")


@pytest.fixture(scope="module")
def air():
    return truth("md11_bare_airframe")["records"]["sweeps_and_phugoid"]["airframe"]


def _p(run, fit):
    return run[0]["fits"][fit]["params"]


def test_writes_pdf(run):
    assert_pdf(run[1])


def test_phugoid_fixed_from_pull_and_release(run, air):
    for fit in ("flight", "model"):
        f = _p(run, fit)
        assert f["omega_ph"]["source"] == "phugoid.flight.omega"
        assert f["zeta_ph"]["source"] == "phugoid.flight.zeta"
        assert _close(f["omega_ph"]["value"], air["omega_ph"], "omega_ph")  # 0.085
        assert _close(f["zeta_ph"]["value"], air["zeta_ph"], "zeta_ph")  # 0.06
        assert f["q_flight.tau" if fit == "flight" else "q_sim.tau"]["value"] == 0.0


def test_flight_fit_against_the_truth(run, air):
    """omega_sp 1.25, zeta_sp 0.45, 1/T_theta2 0.85 and nz's tail-lift zero pair
    (-5.83, +6.06) of the airframe that generated the record."""
    p = {k: v["value"] for k, v in _p(run, "flight").items()}
    got = {"omega_sp": (p["omega_sp"], air["omega_sp"]),
           "zeta_sp": (p["zeta_sp"], air["zeta_sp"]),
           "inv_T_theta2": (p["q_flight.inv_T_theta2"], air["inv_T_theta2"]),
           "inv_T_nz_rhp": (p["nz_flight.inv_T_nz1"], air["inv_T_nz"][0]),
           "inv_T_nz_lhp": (p["nz_flight.inv_T_nz4"], air["inv_T_nz"][3])}
    bad = {q: v for q, v in got.items() if not _close(*v, q)}
    assert bad == {}, f"outside the Monte-Carlo tolerance: {bad}"


def test_the_fit_says_the_nz_zeros_are_not_resolved(run, air):
    """At 10 Hz nz is coherent only to about 3 rad/s: the Monte Carlo spread of the tail-lift
    zero is 2.9 rad/s (sd) around -5.83, so the data do not resolve it. The fit must say so:
    a stated standard error of the same size, or a correlation warning naming it."""
    f = run[0]["fits"]["flight"]
    p = f["params"]["nz_flight.inv_T_nz1"]
    named = [w for w in f["warnings"] if "nz_flight.inv_T_nz1" in w and "correlated" in w]
    assert p["stderr"] >= 1.0 or named, (p, f["warnings"])
    assert p["value"] < 0  # on the right half plane, as the spec's bounds require


def test_model_fit_against_the_truth(run, air):
    """The noise-free model analysed like the flight data: what the method alone gives."""
    p = {k: v["value"] for k, v in _p(run, "model").items()}
    assert _close(p["omega_sp"], air["omega_sp"], "model_omega_sp")
    assert _close(p["zeta_sp"], air["zeta_sp"], "model_zeta_sp")
    assert _close(p["nz_sim.inv_T_nz1"], air["inv_T_nz"][0], "model_inv_T_nz_rhp")


def test_an_unresolved_parameter_is_reported(run, air):
    """1/T_theta1 (0.022 rad/s) lies far below the 0.5 rad/s fit range: the fit reports it
    at its bound or with a standard error as large as the value, with a warning, or its
    3-sigma interval holds the truth."""
    f = run[0]["fits"]["flight"]
    p = f["params"]["q_flight.inv_T_theta1"]
    if p["at_bound"]:
        assert any("q_flight.inv_T_theta1" in w and "bound" in w for w in f["warnings"])
    elif p["stderr"] is None or p["stderr"] < abs(p["value"]):
        assert abs(p["value"] - air["inv_T_theta1"]) <= 3 * p["stderr"]


def test_model_is_valid_against_flight(run):
    """The model is the generating truth: never shown false. The 10 Hz databus records
    (noisy, nz coherent only to ~2.7 rad/s) cannot show it inside MUAD over 0.5-6 rad/s at
    95 %: inconclusive, saying which band lacks coherence and how much more data."""
    c = comparison(run[0], "model_vs_flight")
    assert c["verdict"] == "inconclusive"
    assert all(p["outcome"] != "fail" for p in c["components"])
    assert not any(d["significant"] for d in c["param_differences"])
    assert "coherent data from" in c["resolve"] and "record length" in c["resolve"]


def test_golden(run):
    check_golden(run[0], "campaign_md11_bare_airframe", GOLDEN_TOLERANCES, drop=GOLDEN_DROP)


def test_the_tolerances_are_the_monte_carlo_figures():
    for q, (b, s) in MC.items():
        assert abs(b) + 3 * s - 1e-4 <= TOL[q] <= 1.1 * (abs(b) + 3 * s) + 1e-3
