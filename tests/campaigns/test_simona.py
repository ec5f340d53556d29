"""specs/simona.yaml against the generating truth (examples/simona) and its golden file."""

import pytest

from tests.campaigns.campaign_helpers import (
    GOLDEN_DROP,
    GOLDEN_TOLERANCES,
    assert_pdf,
    params,
    run_campaign,
    truth,
)
from tests.golden import check_golden


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return run_campaign("simona", tmp_path_factory.mktemp("simona") / "report")


def test_writes_pdf(run):
    assert_pdf(run[1])


def test_column_matches_truth(run):
    res, _ = run
    feel = truth("simona")["records"]["column_sweeps"]["feel"]
    p = params(res, "column")
    assert p["omega"] == pytest.approx(feel["omega"], rel=0.02)  # 20.4 rad/s
    assert abs(p["zeta"] - feel["zeta"]) <= 0.03  # 0.41
    assert res["fits"]["column"]["cost"] <= 1.0  # seed: 0.6


def test_motion_delay_matches_truth(run):
    res, _ = run
    eq = truth("simona")["records"]["motion_pitch"]["equivalent_delay"]
    fit = res["fits"]["motion_pitch"]
    free = [k for k, p in fit["params"].items() if not p["fixed"]]
    assert free == ["tau"]  # seed: only the time delay was free
    assert abs(fit["params"]["tau"]["value"] - eq["tau_s"]) <= 0.002  # 0.012 s
    assert fit["cost"] <= 1.0  # seed: 0.5


def test_golden(run):
    check_golden(run[0], "campaign_simona", GOLDEN_TOLERANCES, drop=GOLDEN_DROP)
