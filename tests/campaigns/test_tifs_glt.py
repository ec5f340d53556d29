"""specs/tifs_glt.yaml against the generating truth (examples/tifs_glt) and its golden file."""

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
    return run_campaign("tifs_glt", tmp_path_factory.mktemp("tifs") / "report")


@pytest.fixture(scope="module")
def rec():
    return truth("tifs_glt")["records"]["glt_sweeps"]


def test_writes_pdf(run):
    assert_pdf(run[1])


def test_model_row_matches_truth(run, rec):
    t = rec["q_model_equivalent"]  # 1.220 / 0.71 / 0.150 s (seed Table 1)
    p = params(run[0], "q_model")
    assert abs(p["omega_sp"] - t["omega_sp"]) <= 0.03
    assert abs(p["zeta_sp"] - t["zeta_sp"]) <= 0.03
    assert abs(p["tau"] - t["tau_s"]) <= 0.01


def test_design_fit_is_the_design(run, rec):
    d = rec["design"]
    p = params(run[0], "design")
    assert p["omega_sp"] == pytest.approx(d["omega_sp"], rel=1e-6)
    assert p["zeta_sp"] == pytest.approx(d["zeta_sp"], rel=1e-6)
    assert p["tau"] == pytest.approx(d["tau_s"], rel=1e-6)


def test_tifs_row_differences_from_design_are_reported(run, rec):
    t = rec["q_tifs_equivalent"]  # ~1.37 / 0.80 / 0.200 s
    p = params(run[0], "q_tifs")
    assert abs(p["omega_sp"] - t["omega_sp"]) <= 0.05
    assert abs(p["zeta_sp"] - t["zeta_sp"]) <= 0.05
    assert abs(p["tau"] - t["tau_s"]) <= 0.01
    c = comparison(run[0], "tifs_vs_design")
    assert c["verdict"] == "fail"
    diffs = {d["name"]: d for d in c["param_differences"]}
    for name in ("tau", "zeta_sp"):
        assert diffs[name]["significant"]
        assert diffs[name]["difference"] > 0  # TIFS: more delay, more damping
    assert diffs["tau"]["outcome"] == "fail"  # shown beyond the Table 1 tolerance
    # zeta_sp: 0.80 against 0.70 (truth 0.81), tolerance 0.05. Its standard error counts the
    # correlation of the response's errors between neighbouring cost points (0.016 -> 0.028;
    # without it the benchmark's 95 % intervals covered 1/T_theta2 and omega_sp in 69-88 %
    # of runs, benchmarks/loes_accuracy.py), so 0.098 +- 0.069 no longer clears the
    # tolerance at 95 %: not shown beyond it, never shown within it
    assert diffs["zeta_sp"]["outcome"] in ("fail", "inconclusive")
    assert "Decided by: parameters" in c["reasons"][0]
    # the model computer's row reproduces the design within the Table 1 tolerances
    assert comparison(run[0], "model_vs_design")["verdict"] == "pass"


def test_model_following_bands(run, rec):
    c = comparison(run[0], "following_q")
    lo_t, hi_t = rec["model_following"]["above_muad_upper_gain_rad_s"]  # 3.12-7.31 rad/s
    text = " ".join(c["reasons"])
    assert "the error exceeds the upper gain envelope from" in text
    # in truth accurate over the required 0.3-2.5 rad/s (the lead starts at 3.1 rad/s):
    # never shown false; the TIFS record's random error cannot show it near 2.4 rad/s,
    # where the lead already uses most of the envelope
    assert c["verdict"] == "inconclusive"
    assert "record length" in c["resolve"]
    # the stated exceedance band lies around the truth's (estimate noise: +/-15 %)
    seg = text.split("the error exceeds the upper gain envelope from ")[1]
    lo, hi = float(seg.split(" to ")[0]), float(seg.split(" to ")[1].split(" ")[0])
    assert lo_t / 1.15 <= lo <= lo_t * 1.15
    assert hi_t / 1.15 <= hi <= hi_t * 1.15


def test_golden(run):
    check_golden(run[0], "campaign_tifs_glt", GOLDEN_TOLERANCES, drop=GOLDEN_DROP)
