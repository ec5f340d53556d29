"""The main job, specs/717_column.yaml, against the generator's documented truth.

Truth: examples/717_column/truth.yaml, written by examples/generate.py from the
simulated models themselves (feel system: seed Eq. 6 form, original column
omega 20.4 rad/s, zeta 0.41 as the seed's SIMONA column; end-to-end q/col_force:
the best seed-Eq. 3 fit of the exact response).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import loes, pipeline
from fqcheck.data import TransferFunctionModel
from fqcheck.freqresp import model_response
from fqcheck.report import results_to_json
from fqcheck.report.results import Results
from tests.campaigns.campaign_helpers import GOLDEN_DROP, GOLDEN_TOLERANCES
from tests.golden import check_golden

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "specs" / "717_column.yaml"
TRUTH = yaml.safe_load((ROOT / "examples" / "717_column" / "truth.yaml").read_text())["records"]
CONDITIONS = ("climb", "cruise", "approach")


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


def test_golden(results_json: dict) -> None:
    """results.json pinned with per-key tolerances (regenerate: FQCHECK_UPDATE_GOLDEN=1)."""
    check_golden(results_json, "campaign_717_column", GOLDEN_TOLERANCES, drop=GOLDEN_DROP)


@pytest.mark.parametrize("side", ["orig", "new"])
@pytest.mark.parametrize("condition", CONDITIONS)
def test_column_fit_recovers_the_feel_system(results_json: dict, side: str,
                                             condition: str) -> None:
    """Seed Eq. 6 over 0.3-30 rad/s: omega within 2 %, zeta within 0.03, cost <= 25."""
    feel = TRUTH[f"{side}_{condition}"]["feel"]
    fit = results_json["fits"][f"col_{side}_{condition}"]
    assert fit["params"]["omega"]["value"] == pytest.approx(feel["omega"], rel=0.02)
    assert fit["params"]["zeta"]["value"] == pytest.approx(feel["zeta"], abs=0.03)
    assert fit["cost"] <= 25.0
    assert fit["rating"] == "good"


def test_original_column_is_the_seeds_simona_column(results_json: dict) -> None:
    """The issue's acceptance numbers: 20.4 rad/s within 2 %, 0.41 within 0.03."""
    for condition in CONDITIONS:
        p = results_json["fits"][f"col_orig_{condition}"]["params"]
        assert abs(p["omega"]["value"] / 20.4 - 1.0) <= 0.02
        assert abs(p["zeta"]["value"] - 0.41) <= 0.03


def _equivalent_of_exact(results: Results, fit_id: str, record: str) -> dict[str, float]:
    """The same LOES (form, range, fixed values) fitted to the EXACT q/col_force of the
    generating model: what a perfect frequency response would give."""
    tf = TRUTH[record]["transfer_functions"]["q/col_force"]
    model = TransferFunctionModel(tuple(tf["num"]), tuple(tf["den"]), float(tf["delay_s"]))
    fit = results.fits[fit_id]
    exact = model_response(model, np.geomspace(0.05, 30, 400))
    fixed = {n: p.value for n, p in fit.params.items() if p.fixed}
    ref = loes.fit([exact], fit.form, fit.range, fixed=fixed)
    return {n: p.value for n, p in ref.params.items()}


@pytest.mark.parametrize("side", ["orig", "new"])
@pytest.mark.parametrize("condition", CONDITIONS)
def test_end_to_end_fit_recovers_the_equivalent_system(results: Results, side: str,
                                                       condition: str) -> None:
    """q/Fcc, seed Eq. 4 with the phugoid fixed, 0.3-10 rad/s, against the same fit of the
    exact response. The tolerances allow for the measured response's random error
    (turbulence, sensor and pilot-remnant noise). zeta_sp: 0.03 or three of the fit's
    standard errors, whichever is larger. Why: the fit no longer carries the resolution
    bias (+0.014 in zeta on these records, ``fqcheck.loes.smoothing``) that offset the
    random error of the six records (mean -0.011), and the standard errors are calibrated
    (95 % intervals cover the truth in 93-99 % of runs, benchmarks/loes_accuracy.py): on
    new_approach zeta is 0.034 low, 1.7 of its standard error 0.020, and a fixed 0.03
    (1.5 sigma there) would fail one honest record in eight."""
    truth = _equivalent_of_exact(results, f"q_{side}_{condition}", f"{side}_{condition}")
    p = results.fits[f"q_{side}_{condition}"].params
    assert p["omega_sp"].value == pytest.approx(truth["omega_sp"], rel=0.03)
    assert abs(p["zeta_sp"].value - truth["zeta_sp"]) <= max(0.03, 3.0 * p["zeta_sp"].stderr)
    assert p["tau"].value == pytest.approx(truth["tau"], abs=0.01)
    assert p["omega_ph"].fixed and p["zeta_ph"].fixed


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
    """The truth differs by 3 % in omega and 0.02 in zeta: inside MUAD, a pass; the
    parameter differences are real and must be reported as resolved by the data."""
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
        assert "record length" in end["resolve"] or "estimate itself" in end["resolve"]
    assert results_json["verdict"] == "inconclusive"
