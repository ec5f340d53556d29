"""The main job, specs/717_column.yaml, against the generator's documented truth.

Truth: examples/717_column/truth.yaml, written by examples/generate.py from the simulated
models themselves (feel system: seed Eq. 6 form, original column omega 20.4 rad/s, zeta
0.41 as the seed's SIMONA column, redesigned column 19.8 rad/s, 0.43; airframe: Eq. 4/5
read from the state space; end-to-end q/col_force: the best seed-Eq. 3 fit of the exact
response with the airframe's phugoid and zeros). Every fixed value of the spec is a result
of the campaign (phugoid from the pull-and-release, zeros from the q + nz fit).

Tolerances: ``python benchmarks/campaign_monte_carlo.py 717_column --seeds 20`` (the
committed records excluded): per record the bias b and sd s of the error over 20 other
realisations; tol = |b| + 3 s rounded up, the largest over the six records (MC below).
The feel-system zeta tolerance is small enough to tell the two columns apart: their truths
differ by 0.02, and the test checks that each column's fit would fail against the other's.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from fqcheck import pipeline
from fqcheck.report import results_to_json
from fqcheck.report.results import Results
from tests.campaigns.campaign_helpers import GOLDEN_DROP, GOLDEN_TOLERANCES
from tests.golden import check_golden

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "specs" / "717_column.yaml"
TRUTH = yaml.safe_load((ROOT / "examples" / "717_column" / "truth.yaml").read_text())["records"]
CONDITIONS = ("climb", "cruise", "approach")
RECORDS = tuple(f"{s}_{c}" for s in ("orig", "new") for c in CONDITIONS)

# Monte Carlo (bias, sd) per quantity, the worst record; tol = |bias| + 3 sd rounded up.
MC: dict[str, tuple[float, float]] = {
    "feel_omega": (-0.00171, 0.00263),  # orig_approach
    "feel_zeta": (0.00030, 0.00162),  # new_approach
    "omega_sp": (-0.00192, 0.04046),  # new_approach
    "zeta_sp": (0.02278, 0.02098),  # new_approach
    "inv_T_theta2": (0.00081, 0.13359),  # new_approach
    "omega_ph": (0.00060, 0.01134),  # orig_approach
    "zeta_ph": (-0.00319, 0.01019),  # orig_approach
    "e2e_omega_sp": (-0.00415, 0.04082),  # new_approach
    "e2e_zeta_sp": (0.02183, 0.01928),  # new_approach
    "tau_e": (0.00028, 0.00201),  # new_approach
}
TOL: dict[str, float] = {
    "feel_omega": 0.0097,
    "feel_zeta": 0.0052,
    "omega_sp": 0.13,
    "zeta_sp": 0.086,
    "inv_T_theta2": 0.41,
    "omega_ph": 0.035,
    "zeta_ph": 0.034,
    "e2e_omega_sp": 0.13,
    "e2e_zeta_sp": 0.08,
    "tau_e": 0.0064,
}
REL = {"feel_omega", "omega_sp", "inv_T_theta2", "e2e_omega_sp", "omega_ph"}


def _close(est: float, truth: float, q: str) -> bool:
    err = est / truth - 1.0 if q in REL else est - truth
    return abs(err) <= TOL[q]


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Results, Path]:
    """The main job as the CLI runs it: results and the written report directory."""
    out = tmp_path_factory.mktemp("717_column") / "report"
    return pipeline.run_to(SPEC, out), out


@pytest.fixture(scope="module")
def results(run: tuple[Results, Path]) -> Results:
    return run[0]


@pytest.fixture(scope="module")
def results_json(run: tuple[Results, Path]) -> dict:
    return json.loads((run[1] / "results.json").read_text())


def test_writes_the_report(run: tuple[Results, Path]) -> None:
    out = run[1]
    assert (out / "report.pdf").read_bytes()[:5] == b"%PDF-"
    assert (out / "report.html").stat().st_size > 10_000
    assert json.loads((out / "results.json").read_text()) == results_to_json(run[0])


def test_the_report_is_24_pages_at_most_and_keeps_every_item(run: tuple[Results, Path]
                                                              ) -> None:
    """Issue 16: at most 24 pages, and no item lost on the way: every fit's figure and
    parameter table, every check and every comparison is in the PDF's text."""
    from pypdf import PdfReader

    results, out = run
    reader = PdfReader(out / "report.pdf")
    assert len(reader.pages) <= 24
    text = " ".join(" ".join((p.extract_text() or "").split()) for p in reader.pages)
    for fid in results.fits:
        assert f"Fit {fid}:" in text and f"Parameters of {fid}" in text, fid
    for no, check in enumerate(results.checks, start=1):
        assert f"check {no}, {check.id}" in text, check.id
    for comparison in results.comparisons:
        assert f"Comparison {comparison.id}." in text, comparison.id


def test_golden(results_json: dict) -> None:
    """results.json pinned with per-key tolerances (regenerate: FQCHECK_UPDATE_GOLDEN=1)."""
    check_golden(results_json, "campaign_717_column", GOLDEN_TOLERANCES, drop=GOLDEN_DROP)


@pytest.mark.parametrize("record", RECORDS)
def test_column_fit_recovers_the_feel_system(results_json: dict, record: str) -> None:
    """Seed Eq. 6 over 0.3-30 rad/s against the feel system that generated the record."""
    feel = TRUTH[record]["feel"]
    fit = results_json["fits"][f"col_{record}"]
    assert _close(fit["params"]["omega"]["value"], feel["omega"], "feel_omega")
    assert _close(fit["params"]["zeta"]["value"], feel["zeta"], "feel_zeta")
    assert fit["rating"] == "good"


@pytest.mark.parametrize("condition", CONDITIONS)
def test_the_tolerance_tells_the_two_columns_apart(results_json: dict, condition: str) -> None:
    """Swap the truths: each column's fit lies outside the tolerance around the other
    column's omega and zeta (truths 20.4 / 0.41 and 19.8 / 0.43)."""
    for side, other in (("orig", "new"), ("new", "orig")):
        p = results_json["fits"][f"col_{side}_{condition}"]["params"]
        feel = TRUTH[f"{other}_{condition}"]["feel"]
        assert not _close(p["zeta"]["value"], feel["zeta"], "feel_zeta")
        assert not _close(p["omega"]["value"], feel["omega"], "feel_omega")


@pytest.mark.parametrize("record", RECORDS)
def test_airframe_and_end_to_end_against_the_truth(results: Results, record: str) -> None:
    """q + nz / col_pos (Eqs. 4, 5) against the airframe, q/col_force against the truth's
    end-to-end equivalent system; the phugoid from the pull-and-release."""
    a = TRUTH[record]["airframe"]
    e = TRUTH[record]["end_to_end_q_col_force_equivalent"]
    sp = results.fits[f"sp_{record}"].params
    q = results.fits[f"q_{record}"].params
    got = {
        "omega_sp": (sp["omega_sp"].value, a["omega_sp"]),
        "zeta_sp": (sp["zeta_sp"].value, a["zeta_sp"]),
        "inv_T_theta2": (sp[f"qx_{record}.inv_T_theta2"].value, a["inv_T_theta2"]),
        "omega_ph": (sp["omega_ph"].value, a["omega_ph"]),
        "zeta_ph": (sp["zeta_ph"].value, a["zeta_ph"]),
        "e2e_omega_sp": (q["omega_sp"].value, e["omega_sp"]),
        "e2e_zeta_sp": (q["zeta_sp"].value, e["zeta_sp"]),
        "tau_e": (q["tau"].value, e["tau_s"]),
    }
    bad = {k: v for k, v in got.items() if not _close(*v, k)}
    assert bad == {}, f"outside the Monte-Carlo tolerance ({record}): {bad}"
    assert sp["omega_ph"].source == f"phugoid.{record}.omega"
    assert q["inv_T_theta2"].source == f"fits.sp_{record}.inv_T_theta2"
    assert q["inv_T_theta2"].value == sp[f"qx_{record}.inv_T_theta2"].value


def test_every_check_passes_and_the_delay_is_level_1(results_json: dict) -> None:
    """End-to-end equivalent delays 0.08-0.09 s (truth) are Level 1 (<= 0.10 s)."""
    delays = [c for c in results_json["checks"] if c["criterion"] == "equivalent_time_delay"]
    assert len(delays) == 6
    assert all(c["level"] == 1 and c["level_range"] == [1, 1] for c in delays)
    assert all(c["outcome"] == "pass" for c in delays)
    # every fit's HOS/LOES mismatch is inside MUAD in truth (the end-to-end equivalent of
    # truth.yaml has cost ~1): no check may fail; the turbulent q records cannot show it
    # at 95 % (random error ~0.35 dB against the 1.3 dB envelope near 2 rad/s)
    assert not [c["id"] for c in results_json["checks"] if c["outcome"] == "fail"]
    column = [c for c in results_json["checks"] if c["fit"].startswith("col_")]
    assert all(c["outcome"] == "pass" for c in column)


def test_the_redesigned_column_is_transparent(results_json: dict) -> None:
    """The feel-system truth differs by 3 % in omega and 0.02 in zeta: inside MUAD, a pass;
    the omega difference is real and must be reported as resolved by the data."""
    by_id = {c["id"]: c for c in results_json["comparisons"]}
    for condition in CONDITIONS:
        column = by_id[f"column_{condition}"]
        assert column["verdict"] == "pass"
        moved = {d["name"] for d in column["param_differences"] if d["significant"]}
        assert "omega" in moved
        # in truth the end-to-end difference is inside MUAD: never shown false; on these
        # records (turbulence, two sweeps) not shown either, and the report says how much
        # more data would show it
        end = by_id[f"end_to_end_{condition}"]
        assert end["verdict"] == "inconclusive"
        assert any(w in end["resolve"] for w in ("record length", "estimate itself",
                                                 "more data"))
    assert results_json["verdict"] == "inconclusive"


def test_the_tolerances_are_the_monte_carlo_figures() -> None:
    for q, (b, s) in MC.items():
        assert abs(b) + 3 * s <= TOL[q] <= 1.1 * (abs(b) + 3 * s) + 1e-3
