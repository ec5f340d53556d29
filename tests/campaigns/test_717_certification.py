"""specs/717_certification.yaml against the generator's truth (examples/717_certification).

Every fixed value of the spec is a result of the campaign (the phugoid from the
pull-and-release, 1/T_theta1,2 from the simultaneous q + nz fit) or a structural zero, so
the CAP and equivalent-delay Levels come from identified parameters; the truth they are
checked against is the generating model (truth.yaml) and the Levels the generator derives
from the standards' numbers it writes down itself (``expected_levels``,
examples/sweepgen/standards.py). A run Level may differ from the truth Level only where
the truth lies within the measurement tolerance of a boundary; the run must then flag its
Level as uncertain.

Tolerances: ``python benchmarks/campaign_monte_carlo.py 717_certification --seeds 20`` (the
committed records excluded): for each condition the bias b and the sample sd s of the error
(estimate - truth, or estimate / truth - 1 for the relative ones) over 20 other realisations
of the same record (pilot, gust and sensor noise drawn again); tol = |b| + 3 s, rounded up.
See MC below for the figures. Bandwidth (theta/col_force from 0.3 rad/s, same run): w_BW,phase
and w_180 relative, tau_p absolute.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import criteria, pipeline
from fqcheck.criteria.bandwidth import bandwidth_parameters, level_regions, polygon_level
from fqcheck.criteria.inputs import CriterionInputs, FrequencyData, Options
from fqcheck.report import render_html
from fqcheck.report.results import Results

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "specs" / "717_certification.yaml"
TRUTH = yaml.safe_load((ROOT / "examples" / "717_certification" / "truth.yaml")
                       .read_text())["records"]
CONDITIONS = ("climb", "cruise", "approach", "landing")
KINDS = ("cap", "zeta_sp", "delay", "bandwidth")

# Monte Carlo, 20 realisations per condition: (bias, sd) of the error, then tol = |bias| + 3 sd
# rounded up. Relative for omega_sp, inv_T_theta2, n/alpha, CAP, omega_ph, w_BW and w_180;
# absolute (s or -) otherwise.
MC: dict[str, dict[str, tuple[float, float]]] = {
    "omega_sp": {"climb": (0.01830, 0.02132), "cruise": (0.00884, 0.00947),
        "approach": (0.01839, 0.03589), "landing": (0.07568, 0.04113)},
    "zeta_sp": {"climb": (0.02691, 0.01736), "cruise": (0.01697, 0.00809),
        "approach": (0.02939, 0.01314), "landing": (0.05038, 0.02795)},
    "inv_T_theta2": {"climb": (0.03457, 0.06906), "cruise": (0.00542, 0.04032),
        "approach": (0.04701, 0.13446), "landing": (0.26368, 0.15816)},
    "tau_airframe": {"climb": (0.00199, 0.00314), "cruise": (0.00162, 0.00239),
        "approach": (0.00209, 0.00326), "landing": (0.00297, 0.00309)},
    "omega_ph": {"climb": (-0.00203, 0.00452), "cruise": (-0.00039, 0.00433),
        "approach": (0.00466, 0.01172), "landing": (0.00511, 0.01682)},
    "zeta_ph": {"climb": (0.00136, 0.00707), "cruise": (-0.00037, 0.00445),
        "approach": (0.00146, 0.01473), "landing": (0.00314, 0.01441)},
    "e2e_omega_sp": {"climb": (0.01156, 0.01992), "cruise": (0.00451, 0.00826),
        "approach": (0.01235, 0.03633), "landing": (0.07116, 0.04246)},
    "e2e_zeta_sp": {"climb": (0.01650, 0.01517), "cruise": (0.01460, 0.00780),
        "approach": (0.01663, 0.01006), "landing": (0.02829, 0.02254)},
    "tau_e": {"climb": (-0.00035, 0.00201), "cruise": (0.00039, 0.00147),
        "approach": (0.00011, 0.00157), "landing": (0.00041, 0.00147)},
    "CAP": {"climb": (0.00470, 0.03715), "cruise": (0.01340, 0.03023),
        "approach": (-0.00090, 0.06543), "landing": (-0.07725, 0.05740)},
    "n_alpha": {"climb": (0.03457, 0.06906), "cruise": (0.00542, 0.04032),
        "approach": (0.04701, 0.13446), "landing": (0.26368, 0.15816)},
    "omega_bw_phase": {"climb": (0.02386, 0.03286), "cruise": (0.04232, 0.04141),
        "approach": (0.02552, 0.02575), "landing": (0.01032, 0.02895)},
    "omega_180": {"climb": (0.01560, 0.03542), "cruise": (0.02776, 0.02970),
        "approach": (0.00387, 0.02317), "landing": (0.01562, 0.02569)},
    "tau_p": {"climb": (-0.00017, 0.00404), "cruise": (0.00008, 0.00483),
        "approach": (0.00025, 0.00237), "landing": (0.00005, 0.00438)},
}
TOL: dict[str, dict[str, float]] = {
    "omega_sp": {"climb": 0.083, "cruise": 0.038, "approach": 0.13, "landing": 0.2},
    "zeta_sp": {"climb": 0.079, "cruise": 0.042, "approach": 0.069, "landing": 0.14},
    "inv_T_theta2": {"climb": 0.25, "cruise": 0.13, "approach": 0.46, "landing": 0.74},
    "tau_airframe": {"climb": 0.012, "cruise": 0.0089, "approach": 0.012, "landing": 0.013},
    "omega_ph": {"climb": 0.016, "cruise": 0.014, "approach": 0.04, "landing": 0.056},
    "zeta_ph": {"climb": 0.023, "cruise": 0.014, "approach": 0.046, "landing": 0.047},
    "e2e_omega_sp": {"climb": 0.072, "cruise": 0.03, "approach": 0.13, "landing": 0.2},
    "e2e_zeta_sp": {"climb": 0.063, "cruise": 0.039, "approach": 0.047, "landing": 0.096},
    "tau_e": {"climb": 0.0064, "cruise": 0.0049, "approach": 0.0049, "landing": 0.0049},
    "CAP": {"climb": 0.12, "cruise": 0.11, "approach": 0.2, "landing": 0.25},
    "n_alpha": {"climb": 0.25, "cruise": 0.13, "approach": 0.46, "landing": 0.74},
    "omega_bw_phase": {"climb": 0.13, "cruise": 0.17, "approach": 0.11, "landing": 0.098},
    "omega_180": {"climb": 0.13, "cruise": 0.12, "approach": 0.074, "landing": 0.093},
    "tau_p": {"climb": 0.013, "cruise": 0.015, "approach": 0.0074, "landing": 0.014},
}
REL = {"omega_sp", "inv_T_theta2", "CAP", "n_alpha", "omega_ph", "e2e_omega_sp",
       "omega_bw_phase", "omega_180"}


def _tol(q: str, c: str) -> float:
    return TOL[q][c]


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


def _close(est: float, truth: float, q: str, c: str) -> bool:
    err = est / truth - 1.0 if q in REL else est - truth
    return abs(err) <= _tol(q, c)


def truth_verdict(kind: str, condition: str) -> criteria.Verdict:
    """fqcheck's criterion on the TRUE inputs with stderr = the Monte-Carlo tolerance: its
    ``level_uncertain`` says whether the tolerance straddles a boundary."""
    rec = TRUTH[condition]
    a = rec["airframe"]
    opts = _options(condition)
    if kind in ("cap", "zeta_sp"):
        inputs = CriterionInputs(
            params={"omega_sp": (a["omega_sp"], _tol("omega_sp", condition) * a["omega_sp"]),
                    "zeta_sp": (a["zeta_sp"], _tol("zeta_sp", condition)),
                    "inv_T_theta2": (a["inv_T_theta2"],
                                     _tol("inv_T_theta2", condition) * a["inv_T_theta2"])},
            V_tas_mps=rec["condition"]["V_tas_mps"])
        return criteria.evaluate(kind, inputs, opts)
    if kind == "delay":
        tau = rec["end_to_end_q_col_force_equivalent"]["tau_s"]
        return criteria.evaluate("equivalent_time_delay",
                                 CriterionInputs(params={"tau": (tau, _tol("tau_e", condition))}),
                                 opts)
    omega = np.geomspace(0.3, 12.6, 2000)
    return criteria.evaluate("bandwidth", CriterionInputs(response=_exact_theta(condition, omega)),
                             opts)


def truth_level(kind: str, condition: str) -> int | None:
    """The generator's Level of the true parameters (its own table of the standards)."""
    exp = TRUTH[condition]["expected_levels"]
    if kind == "cap":  # the CAP requirement: CAP and zeta_sp both in the Level's limits
        return int(max(exp["CAP"], exp["zeta_sp"]))
    if kind == "zeta_sp":
        return int(exp["zeta_sp"])
    if kind == "delay":
        return int(exp["equivalent_delay"])
    return truth_verdict("bandwidth", condition).level


def bandwidth_levels_within_tolerance(condition: str) -> set[int]:
    """Bandwidth Levels over the tolerance box around the true (w_BW, tau_p)."""
    v = truth_verdict("bandwidth", condition)
    regions = level_regions(criteria.default_boundaries(), _options(condition))
    w, tp = v.values["omega_bw"], v.values["tau_p"]
    return {polygon_level(w * (1 + sw * _tol("omega_bw_phase", condition)),
                          tp + st * _tol("tau_p", condition), regions)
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
    """fqcheck's boundaries read the true parameters as the generator's own table of the
    standards does (two transcriptions of the same numbers agree)."""
    for c in CONDITIONS:
        for kind in ("cap", "zeta_sp", "delay"):
            assert truth_verdict(kind, c).level == truth_level(kind, c), (kind, c)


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
    level = truth_level(kind, condition)
    if check["level"] == level:
        return
    # A difference is allowed only where the tolerance straddles a boundary
    assert level is not None and abs(check["level"] - level) <= 1
    if kind == "bandwidth":
        assert check["level"] in bandwidth_levels_within_tolerance(condition)
    else:
        assert truth.level_uncertain is True
        corners = truth.details["corner_levels"]
        assert isinstance(corners, list) and check["level"] in corners
        lo, hi = check["level_range"]  # the run's Levels over its parameters' uncertainty
        assert lo <= level <= hi, "the run's Level range must hold the truth's Level"


@pytest.mark.parametrize("condition", CONDITIONS)
def test_fits_recover_the_airframe(run: tuple[Results, dict, Path], condition: str) -> None:
    """q + nz / col_pos (seed Eqs. 4, 5) against the airframe; q/col_force against the
    truth's end-to-end equivalent (its 0.1-10 rad/s fit of the exact response); CAP and
    n/alpha of the check against the airframe's."""
    a = TRUTH[condition]["airframe"]
    e = TRUTH[condition]["end_to_end_q_col_force_equivalent"]
    fits = run[1]["fits"]
    sp = {k: p["value"] for k, p in fits[f"sp_{condition}"]["params"].items()}
    e2e = {k: p["value"] for k, p in fits[f"e2e_{condition}"]["params"].items()}
    cap = _checks(run[1])[f"cap_{condition}"]["values"]
    got = {
        "omega_sp": (sp["omega_sp"], a["omega_sp"]),
        "zeta_sp": (sp["zeta_sp"], a["zeta_sp"]),
        "inv_T_theta2": (sp[f"q_{condition}.inv_T_theta2"], a["inv_T_theta2"]),
        "tau_airframe": (sp["tau"], a["tau_s"]),
        "e2e_omega_sp": (e2e["omega_sp"], e["omega_sp"]),
        "e2e_zeta_sp": (e2e["zeta_sp"], e["zeta_sp"]),
        "tau_e": (e2e["tau"], e["tau_s"]),
        "CAP": (cap["cap"], a["CAP"]),
        "n_alpha": (cap["n_alpha"], a["n_alpha_g_per_rad"]),
    }
    bad = {q: v for q, v in got.items() if not _close(*v, q, condition)}
    assert bad == {}, f"outside the Monte-Carlo tolerance ({condition}): {bad}"


@pytest.mark.parametrize("condition", CONDITIONS)
def test_the_phugoid_comes_from_the_pull_and_release(run: tuple[Results, dict, Path],
                                                     condition: str) -> None:
    a = TRUTH[condition]["airframe"]
    for fit in (f"sp_{condition}", f"e2e_{condition}"):
        p = run[1]["fits"][fit]["params"]
        for name, q in (("omega_ph", "omega_ph"), ("zeta_ph", "zeta_ph")):
            assert p[name]["fixed"] and p[name]["source"] == f"phugoid.{condition}.{name[:-3]}"
            assert _close(p[name]["value"], a[name], q, condition), (fit, name, p[name])


@pytest.mark.parametrize("condition", CONDITIONS)
def test_every_fixed_value_is_identified_or_structural(run: tuple[Results, dict, Path],
                                                       condition: str) -> None:
    """The Levels come from identified parameters: the end-to-end fit's zeros are the q + nz
    fit's, with their source and standard error; the only number fixed is nz's zero at 0."""
    fits = run[1]["fits"]
    sp, e2e = fits[f"sp_{condition}"]["params"], fits[f"e2e_{condition}"]["params"]
    for fit in (sp, e2e):
        for name, p in fit.items():
            if p["fixed"]:
                assert p.get("source") or (name.endswith("inv_T_nz2") and p["value"] == 0.0)
    for name in ("inv_T_theta1", "inv_T_theta2"):
        src = sp[f"q_{condition}.{name}"]
        assert e2e[name]["value"] == src["value"] and e2e[name]["stderr"] == src["stderr"]
        assert e2e[name]["source"] == f"fits.sp_{condition}.{name}"
    assert not sp[f"q_{condition}.inv_T_theta2"]["fixed"]


@pytest.mark.parametrize("condition", CONDITIONS)
def test_an_unresolved_zero_is_reported_as_such(run: tuple[Results, dict, Path],
                                                condition: str) -> None:
    """1/T_theta1 (0.009-0.105 rad/s) lies below the 0.3 rad/s fit range: where the fit does
    not resolve it, it says so (at a bound, or a standard error as large as the value, and a
    warning in the report); otherwise its stated 3-sigma interval holds the truth."""
    results, rj, _ = run
    p = rj["fits"][f"sp_{condition}"]["params"][f"q_{condition}.inv_T_theta1"]
    truth = TRUTH[condition]["airframe"]["inv_T_theta1"]
    if p["at_bound"] or p["stderr"] is None or p["stderr"] >= abs(p["value"]):
        fit = results.fits[f"sp_{condition}"]
        if p["at_bound"]:
            assert any("inv_T_theta1" in w and "bound" in w for w in fit.warnings)
            assert any("inv_T_theta1" in w and "bound" in w
                       for w in rj["fits"][f"sp_{condition}"]["warnings"])
        return
    assert abs(p["value"] - truth) <= 3 * p["stderr"]


@pytest.mark.parametrize("condition", CONDITIONS)
def test_bandwidth_numbers_against_the_exact_response(run: tuple[Results, dict, Path],
                                                      condition: str) -> None:
    ref = TRUTH[condition]["bandwidth_theta_col_force"]
    v = _checks(run[1])[f"bandwidth_{condition}"]["values"]
    assert _close(v["omega_180"], ref["omega_180"], "omega_180", condition)
    assert _close(v["omega_bw_phase"], ref["omega_BW_phase"], "omega_bw_phase", condition)
    assert _close(v["tau_p"], ref["tau_p_s"], "tau_p", condition)


def test_cap_uses_the_conditions_airspeed_and_the_identified_zero(
        run: tuple[Results, dict, Path]) -> None:
    """n/alpha = (V/g)(1/T_theta2) with the dataset's V_tas and the q + nz fit's 1/T_theta2."""
    for c in CONDITIONS:
        v = _checks(run[1])[f"cap_{c}"]["values"]
        it2 = run[1]["fits"][f"sp_{c}"]["params"][f"q_{c}.inv_T_theta2"]["value"]
        V = TRUTH[c]["condition"]["V_tas_mps"]
        assert v["n_alpha"] == pytest.approx(V / 9.80665 * it2, rel=1e-9)
        assert v["cap"] == pytest.approx(v["omega_sp"] ** 2 / v["n_alpha"], rel=1e-9)


def test_the_report_names_where_each_fixed_value_comes_from(run: tuple[Results, dict, Path]
                                                            ) -> None:
    import html
    text = html.unescape(render_html(run[0]))
    for c in CONDITIONS:
        assert f"fixed from phugoid.{c}.omega" in text
        assert f"fixed from fits.sp_{c}.inv_T_theta2" in text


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


def _pdf_section(pdf: Path, title: str) -> str:
    """Text of the pages of the top-level PDF outline entry ending in ``title`` (the
    outline locates it, so only those pages are extracted)."""
    from pypdf import PdfReader
    reader = PdfReader(pdf)
    top = [(str(o.title), int(reader.get_destination_page_number(o) or 0))
           for o in reader.outline if not isinstance(o, list)]
    for i, (name, page) in enumerate(top):
        if name.endswith(title):
            # sections flow on: the next one may start on this one's last page, so that
            # page is read too (whole: a figure's text comes out after the page's body)
            stop = top[i + 1][1] if i + 1 < len(top) else len(reader.pages) - 1
            return "\n".join(reader.pages[k].extract_text() for k in range(page, stop + 1))
    raise AssertionError(f"no section {title!r} in the PDF outline: {[n for n, _ in top]}")


def test_the_tolerances_are_the_monte_carlo_figures() -> None:
    """Each tolerance is |bias| + 3 sd of its Monte Carlo, rounded up, never below it."""
    for q, per in MC.items():
        for c, (b, s) in per.items():
            assert abs(b) + 3 * s - 1e-4 <= TOL[q][c] <= 1.1 * (abs(b) + 3 * s) + 1e-3
    assert math.isfinite(sum(v for per in TOL.values() for v in per.values()))
