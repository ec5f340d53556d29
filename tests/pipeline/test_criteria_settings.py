"""The spec's criteria keys reach the checks: ``settings.standard`` picks the edition's
boundaries, ``flight_phase`` sets the category, and an advisory check (on an unverified
boundary) never fails the campaign unless the check opts in."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from fqcheck import cli

# q/F of a short period with zeta_sp 0.12, between MIL-STD-1797A's Category B Level 3
# minimum 0.10 (Dryden CapCrit.m) and MIL-F-8785C's 0.15 (Table IV)
SPEC = {
    "fqcheck": 1,
    "title": "criteria settings",
    "settings": {"flight_phase": "CR", "required_level": 3},
    "datasets": {
        "sp": {"model": {"num": [2.0, 1.6], "den": [1.0, 0.48, 4.0], "delay": 0.05}},
        "delay": {"model": {"num": [1.0], "den": [1.0], "delay": 0.2}},  # q/F: theta/F e^-0.2s/s
    },
    "responses": {"sp": {"dataset": "sp"}, "theta": {"dataset": "delay"}},
    "fits": {"sp": {"response": "sp", "form": "pitch_rate_sp", "range": [0.3, 10]}},
    "checks": [{"id": "zeta", "criterion": "zeta_sp", "fit": "sp"}],
}


def _run(tmp_path: Path, doc: dict) -> tuple[int, dict]:
    path = tmp_path / "specs" / "s.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    out = tmp_path / "out"
    code = cli.main(["run", str(path), "--out", str(out)])
    return code, json.loads((out / "results.json").read_text())


@pytest.mark.parametrize(("standard", "level", "code"), [
    ("MIL-STD-1797A", 3, 0),  # 0.12 >= 0.10: Level 3, passes the required Level 3
    ("MIL-F-8785C", 4, 1),  # 0.12 < 0.15: worse than Level 3
])
def test_the_standard_picks_the_edition(tmp_path: Path, standard: str, level: int,
                                        code: int) -> None:
    doc = json.loads(json.dumps(SPEC))
    doc["settings"]["standard"] = standard
    got, results = _run(tmp_path, doc)
    check = results["checks"][0]
    assert results["fits"]["sp"]["params"]["zeta_sp"]["value"] == pytest.approx(0.12, rel=1e-5)
    assert (got, check["level"]) == (code, level)
    # the other edition's reading is reported beside the verdict
    (alt,) = check["alternatives"]
    assert alt["boundary"] == "cap.B.level_3.zeta_sp" and alt["level"] == 7 - level
    used = {b["name"]: b for b in check["boundaries"]}["cap.B.level_3.zeta_sp"]
    assert used["document"] == standard and used["ref"] and used["confirmed_by"]


def test_an_advisory_check_does_not_fail_the_claim_unless_enforced(tmp_path: Path) -> None:
    doc = json.loads(json.dumps(SPEC))
    doc["settings"] = {"category": "A"}
    doc["checks"] = [{"id": "bw", "criterion": "bandwidth", "response": "theta"}]
    code, results = _run(tmp_path, doc)
    check = results["checks"][0]  # w_BW 3.93 rad/s, tau_p 0.10 s: Level 2 on the Dryden regions
    assert (check["level"], check["pass"], check["advisory"]) == (2, False, True)
    assert check["boundary_confidence"] == "unverified"
    # an advisory check is never part of the claim; with nothing else in it the claim is
    # not shown either way (docs/statistics.md), exit 1
    assert results["claim"] == []
    assert (code, results["verdict"]) == (1, "inconclusive")
    doc["checks"][0]["options"] = {"enforce_unverified": True}
    code, results = _run(tmp_path / "enforced", doc)
    assert results["checks"][0]["advisory"] is False
    assert (code, results["verdict"]) == (1, "fail")


def test_the_flight_phase_sets_the_category(tmp_path: Path) -> None:
    doc = json.loads(json.dumps(SPEC))
    doc["settings"] = {"flight_phase": "PA"}
    doc["checks"] = [{"id": "bw", "criterion": "bandwidth", "response": "theta"},
                     {"id": "bw_a", "criterion": "bandwidth", "response": "theta",
                      "flight_phase": "TF"}]
    _, results = _run(tmp_path, doc)
    pa, tf = results["checks"]
    assert pa["evaluated"] is False and "Category C" in pa["reason"]  # PA is Category C
    assert tf["evaluated"] is True and tf["level"] == 2  # TF is Category A
