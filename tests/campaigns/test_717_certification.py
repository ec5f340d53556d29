"""specs/717_certification.yaml against the generator's truth (examples/717_certification).

The independent truth of every Level: the same criteria functions and boundaries called on
the TRUE inputs from truth.yaml (airframe omega_sp, zeta_sp, 1/T_theta2 and V_tas for CAP
and damping; the end-to-end equivalent delay of the exact q/col_force for the delay; the
exact theta/col_force for bandwidth and phase delay). A run Level may differ from the truth
Level only where the truth lies within the measurement tolerance of a boundary; then the
LOES-based verdict must say ``level_uncertain`` and the Levels differ by one at most.

Tolerances, from the data quality. A Monte Carlo of the generator's recipe (12 other seeds,
whole-record q/col_pos, the spec's fit) gave for approach and cruise: omega_sp bias +0.6 %,
sd 0.7-1.1 %; zeta_sp bias +0.013/+0.016, sd 0.014/0.007 (the committed approach record
lies at +0.055, 3 sd); tau bias +0.001, sd 0.0015 s. Hence omega_sp 4 %, zeta_sp 0.06,
tau 0.008 s. Bandwidth (8 seeds per condition, theta/col_force from 0.3 rad/s): w_BW,phase
bias +3-6 %, sd 1.5-3.4 %; w_BW,gain and w_180 sd up to 4.7 %, largest error 11 %; tau_p sd
0.003-0.005 s, largest error 0.009 s. Hence 15 % and 0.015 s.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import criteria, pipeline
from fqcheck.criteria.bandwidth import bandwidth_parameters, level_regions, polygon_level
from fqcheck.criteria.inputs import CriterionInputs, FrequencyData, Options
from fqcheck.report.results import Results

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "specs" / "717_certification.yaml"
TRUTH = yaml.safe_load((ROOT / "examples" / "717_certification" / "truth.yaml")
                       .read_text())["records"]
CONDITIONS = ("climb", "cruise", "approach", "landing")
KINDS = ("cap", "zeta_sp", "delay", "bandwidth")

OMEGA_REL_TOL = 0.04
ZETA_TOL = 0.06
TAU_TOL = 0.008  # s
BW_REL_TOL = 0.15  # w_BW and w_180, relative
TAU_P_TOL = 0.015  # s


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Results, dict, Path]:
    out = tmp_path_factory.mktemp("cert") / "report"
    results = pipeline.run_to(SPEC, out)
    return results, json.loads((out / "results.json").read_text()), out


def _checks(results_json: dict) -> dict[str, dict]:
    return {c["id"]: c for c in results_json["checks"]}


def _options(condition: str) -> Options:
    return Options(category=TRUTH[condition]["condition"]["category"], aircraft_class="III")


def _exact_theta(condition: str, omega: np.ndarray) -> FrequencyData:
    tf = TRUTH[condition]["transfer_functions"]["theta/col_force"]
    s = 1j * omega
    H = np.polyval(tf["num"], s) / np.polyval(tf["den"], s) * np.exp(-tf["delay_s"] * s)
    return FrequencyData(omega, H, None, output="theta")


def truth_verdict(kind: str, condition: str) -> criteria.Verdict:
    """The criterion on the true inputs; stderr = the measurement tolerance, so that the
    verdict's ``level_uncertain`` says whether that tolerance straddles a boundary."""
    rec = TRUTH[condition]
    a = rec["airframe"]
    opts = _options(condition)
    if kind in ("cap", "zeta_sp"):
        inputs = CriterionInputs(
            params={"omega_sp": (a["omega_sp"], OMEGA_REL_TOL * a["omega_sp"]),
                    "zeta_sp": (a["zeta_sp"], ZETA_TOL),
                    "inv_T_theta2": (a["inv_T_theta2"], 0.0)},  # fixed in the spec
            V_tas_mps=rec["condition"]["V_tas_mps"])
        return criteria.evaluate(kind, inputs, opts)
    if kind == "delay":
        tau = rec["end_to_end_q_col_force_equivalent"]["tau_s"]
        return criteria.evaluate("equivalent_time_delay",
                                 CriterionInputs(params={"tau": (tau, TAU_TOL)}), opts)
    omega = np.geomspace(0.3, 12.6, 2000)
    return criteria.evaluate("bandwidth", CriterionInputs(response=_exact_theta(condition, omega)),
                             opts)


def bandwidth_levels_within_tolerance(condition: str) -> set[int]:
    """Bandwidth Levels over the tolerance box around the true (w_BW, tau_p)."""
    v = truth_verdict("bandwidth", condition)
    regions = level_regions(criteria.default_boundaries(), _options(condition))
    w, tp = v.values["omega_bw"], v.values["tau_p"]
    return {polygon_level(w * (1 + sw * BW_REL_TOL), tp + st * TAU_P_TOL, regions)
            for sw in (-1, 0, 1) for st in (-1, 0, 1)}


def test_exact_bandwidth_matches_the_generators_numbers() -> None:
    """fqcheck's bandwidth definitions on the exact theta/col_force reproduce the
    generator's own implementation (examples/generate.py) to 0.1 %."""
    for c in CONDITIONS:
        ref = TRUTH[c]["bandwidth_theta_col_force"]
        bp = bandwidth_parameters(_exact_theta(c, np.geomspace(0.3, 12.6, 4000)))
        assert bp.omega_180 == pytest.approx(ref["omega_180"], rel=1e-3)
        assert bp.omega_bw_phase == pytest.approx(ref["omega_BW_phase"], rel=1e-3)
        assert bp.omega_bw_gain == pytest.approx(ref["omega_BW_gain"], rel=1e-3)
        assert bp.tau_p == pytest.approx(ref["tau_p_s"], rel=2e-3)


def test_truth_levels_are_the_documented_expectations() -> None:
    """The truth Levels computed here agree with the expected_levels the generator wrote
    (its own boundary table): the boundaries and the truth are read the same way."""
    for c in CONDITIONS:
        exp = TRUTH[c]["expected_levels"]
        assert truth_verdict("cap", c).level == max(exp["CAP"], exp["zeta_sp"])
        assert truth_verdict("zeta_sp", c).level == exp["zeta_sp"]
        assert truth_verdict("delay", c).level == exp["equivalent_delay"]


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("condition", CONDITIONS)
def test_run_level_equals_truth_level(run: tuple[Results, dict, Path], condition: str,
                                      kind: str) -> None:
    check = _checks(run[1])[f"{kind}_{condition}"]
    truth = truth_verdict(kind, condition)
    assert check["evaluated"] == truth.evaluated, check["reason"]
    if not truth.evaluated:
        # bandwidth: no source gives Category B or C Level regions, so none are shipped;
        # both say so, the numbers are kept
        category = "B" if condition in ("climb", "cruise") else "C"
        assert check["level"] is None and f"Category {category}" in check["reason"]
        assert "omega_bw" in check["values"] and "tau_p" in check["values"]
        return
    if check["level"] == truth.level:
        return
    # A difference is allowed only where the tolerance straddles a boundary
    assert abs(check["level"] - truth.level) <= 1
    if kind == "bandwidth":
        assert check["level"] in bandwidth_levels_within_tolerance(condition)
    else:
        assert truth.level_uncertain is True
        corners = truth.details["corner_levels"]
        assert isinstance(corners, list) and check["level"] in corners
        assert check["level_uncertain"] is True, "the run must flag its Level as uncertain"


def test_the_near_boundary_cases_are_the_cruise_damping_only(
        run: tuple[Results, dict, Path]) -> None:
    """Documented outcome: cruise zeta_sp is 0.27 (Level 2, 0.03 below the Cat B Level 1
    limit 0.30). The record's fit reads Level 2 (0.290 with the correlated composite;
    0.295 with level_uncertain under the former 1/(var + b^2) weights), or Level 1 only
    with level_uncertain. Every other Level equals the truth's."""
    differ = {cid for cid, c in _checks(run[1]).items()
              if c["evaluated"] and c["level"] != truth_verdict(*_split(cid)).level}
    assert differ <= {"cap_cruise", "zeta_sp_cruise"}
    cruise = _checks(run[1])["zeta_sp_cruise"]
    assert cruise["level"] == 2 or cruise["level_uncertain"] is True


def _pdf_section(pdf: Path, title: str) -> str:
    """Text of the pages of the top-level PDF outline entry ending in ``title`` (the
    outline locates it, so only those pages are extracted)."""
    from pypdf import PdfReader
    reader = PdfReader(pdf)
    top = [(str(o.title), int(reader.get_destination_page_number(o) or 0))
           for o in reader.outline if not isinstance(o, list)]
    for i, (name, page) in enumerate(top):
        if name.endswith(title):
            stop = top[i + 1][1] if i + 1 < len(top) else len(reader.pages)
            pages = range(page, max(stop, page + 1))
            return "\n".join(reader.pages[k].extract_text() for k in pages)
    raise AssertionError(f"no section {title!r} in the PDF outline: {[n for n, _ in top]}")


def _split(check_id: str) -> tuple[str, str]:
    kind, condition = check_id.rsplit("_", 1)
    return kind, condition


@pytest.mark.parametrize("condition", CONDITIONS)
def test_fits_recover_the_airframe(run: tuple[Results, dict, Path], condition: str) -> None:
    """q/col_pos (seed Eq. 4) against the airframe; q/col_force against the truth's
    end-to-end equivalent (its 0.1-10 rad/s fit of the exact response)."""
    a = TRUTH[condition]["airframe"]
    e = TRUTH[condition]["end_to_end_q_col_force_equivalent"]
    fits = run[1]["fits"]
    sp = fits[f"sp_{condition}"]["params"]
    assert sp["omega_sp"]["value"] == pytest.approx(a["omega_sp"], rel=OMEGA_REL_TOL)
    assert sp["zeta_sp"]["value"] == pytest.approx(a["zeta_sp"], abs=ZETA_TOL)
    assert sp["tau"]["value"] == pytest.approx(a["tau_s"], abs=TAU_TOL)
    e2e = fits[f"e2e_{condition}"]["params"]
    assert e2e["omega_sp"]["value"] == pytest.approx(e["omega_sp"], rel=OMEGA_REL_TOL)
    assert e2e["zeta_sp"]["value"] == pytest.approx(e["zeta_sp"], abs=ZETA_TOL)
    assert e2e["tau"]["value"] == pytest.approx(e["tau_s"], abs=TAU_TOL)
    for f in (f"sp_{condition}", f"e2e_{condition}"):
        assert fits[f]["cost"] <= 25.0  # seed: good fit
        assert all(fits[f]["params"][n]["fixed"]
                   for n in ("omega_ph", "zeta_ph", "inv_T_theta1", "inv_T_theta2"))


@pytest.mark.parametrize("condition", CONDITIONS)
def test_bandwidth_numbers_against_the_exact_response(run: tuple[Results, dict, Path],
                                                      condition: str) -> None:
    ref = TRUTH[condition]["bandwidth_theta_col_force"]
    v = _checks(run[1])[f"bandwidth_{condition}"]["values"]
    assert v["omega_180"] == pytest.approx(ref["omega_180"], rel=BW_REL_TOL)
    assert v["omega_bw_phase"] == pytest.approx(ref["omega_BW_phase"], rel=BW_REL_TOL)
    assert v["omega_bw_gain"] == pytest.approx(ref["omega_BW_gain"], rel=BW_REL_TOL)
    assert v["tau_p"] == pytest.approx(ref["tau_p_s"], abs=TAU_P_TOL)


def test_cap_uses_the_conditions_airspeed(run: tuple[Results, dict, Path]) -> None:
    """n/alpha = (V/g)(1/T_theta2) with the dataset's V_tas: equals the truth's n/alpha."""
    for c in CONDITIONS:
        v = _checks(run[1])[f"cap_{c}"]["values"]
        assert v["n_alpha"] == pytest.approx(TRUTH[c]["airframe"]["n_alpha_g_per_rad"], rel=1e-4)
        assert v["cap"] == pytest.approx(v["omega_sp"] ** 2 / v["n_alpha"], rel=1e-9)


def test_every_condition_is_in_the_results_and_the_pdf(run: tuple[Results, dict, Path]) -> None:
    results, rj, out = run
    ids = set(_checks(rj))
    assert ids == {f"{k}_{c}" for k in KINDS for c in CONDITIONS}
    # landing delay Level 2, bandwidth not evaluated (no Cat B or C regions in any source),
    # cruise damping (truth zeta_sp 0.27) Level 2, and so its CAP-vs-zeta_sp box
    assert rj["verdict"] == "fail"
    assert {c for c, v in _checks(rj).items() if not v["pass"]} == {
        "delay_landing", "bandwidth_approach", "bandwidth_landing", "bandwidth_climb",
        "bandwidth_cruise", "zeta_sp_cruise", "cap_cruise"}
    section = _pdf_section(out / "report.pdf", "Criteria charts and checks on responses")
    i_cap, i_w = section.find("CAP against ζ_sp"), section.find("ω_sp against n/α")
    i_bw = section.find("Bandwidth: τ_p against ω_BW")
    assert 0 <= i_cap < i_w, "criteria charts missing from the PDF"
    cap_chart = section[i_cap:i_w]
    for c in CONDITIONS:
        assert c in cap_chart, f"{c} not on the CAP chart"
    # no bandwidth check has a Level, so there is no bandwidth chart; the report says why
    assert i_bw < 0
    assert "none found in any source" in " ".join(section.split())
    assert len(results.fits) == 8
