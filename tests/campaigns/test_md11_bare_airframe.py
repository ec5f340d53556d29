"""specs/md11_bare_airframe.yaml against the generating truth and its golden file."""

import pytest

from tests.campaigns.campaign_helpers import (
    GOLDEN_DROP,
    GOLDEN_TOLERANCES,
    assert_pdf,
    comparison,
    params,
    run_campaign,
    truth,
)
from tests.golden import check_golden


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return run_campaign("md11_bare_airframe", tmp_path_factory.mktemp("md11b") / "report")


@pytest.fixture(scope="module")
def air():
    return truth("md11_bare_airframe")["records"]["sweeps_and_phugoid"]["airframe"]


def test_writes_pdf(run):
    assert_pdf(run[1])


def test_phugoid_fixed_from_pull_and_release(run, air):
    for fit in ("flight", "model"):
        f = run[0]["fits"][fit]["params"]
        assert f["omega_ph"]["fixed"] and f["zeta_ph"]["fixed"]
        assert f["omega_ph"]["value"] == pytest.approx(air["omega_ph"], rel=0.05)  # 0.085
        assert abs(f["zeta_ph"]["value"] - air["zeta_ph"]) <= 0.02  # 0.06
        assert f["q_flight.tau" if fit == "flight" else "q_sim.tau"]["value"] == 0.0


@pytest.mark.parametrize("fit", ["flight", "model"])
def test_short_period_matches_truth(run, air, fit):
    p = params(run[0], fit)
    assert abs(p["omega_sp"] - air["omega_sp"]) <= 0.05  # 1.25 rad/s
    assert abs(p["zeta_sp"] - air["zeta_sp"]) <= 0.05  # 0.45
    nz = "nz_flight" if fit == "flight" else "nz_sim"
    assert p[f"{nz}.inv_T_nz1"] < 0  # the tail-lift right-half-plane zero (-5.83)


def test_model_is_valid_against_flight(run):
    """The model is the generating truth: never shown false. The 10 Hz databus records
    (noisy, nz coherent only to ~2.7 rad/s) cannot show it inside MUAD over 0.5-6 rad/s
    at 95 %: inconclusive, saying which band lacks coherence and how much more data."""
    c = comparison(run[0], "model_vs_flight")
    assert c["verdict"] == "inconclusive"
    assert not any(d["significant"] for d in c["param_differences"])
    assert "coherent data from" in c["resolve"] and "record length" in c["resolve"]


def test_golden(run):
    check_golden(run[0], "campaign_md11_bare_airframe", GOLDEN_TOLERANCES, drop=GOLDEN_DROP)
