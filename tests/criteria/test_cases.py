"""One parametrised test over every criterion's case file (tests/criteria/cases/*.yaml).

A case gives plain inputs (params, n_alpha, V_tas_mps, a response as a transfer function
with delay, or mismatch arrays), options, optional boundary sets / overrides, and what the
Verdict must say. The expected numbers come from the reference tables (criteria.md) or from
closed forms noted in each file's header.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck.criteria import (
    BEYOND_LEVEL_3,
    CRITERION_IDS,
    CriterionInputs,
    FrequencyData,
    Mismatch,
    Options,
    evaluate,
    load_boundaries,
)
from fqcheck.criteria.boundaries import DEFAULT_SETS

CASES = Path(__file__).parent / "cases"


def _load() -> list[tuple[str, dict]]:
    out = []
    for f in sorted(CASES.glob("*.yaml")):
        doc = yaml.safe_load(f.read_text())
        for case in doc["cases"]:
            out.append((doc["criterion"], case))
    return out


ALL = _load()


def test_every_criterion_has_a_case_file() -> None:
    assert {c for c, _ in ALL} == set(CRITERION_IDS)


def _response(spec: dict) -> FrequencyData:
    lo, hi, n = spec.get("omega", [0.05, 200.0, 800])
    w = np.logspace(np.log10(lo), np.log10(hi), int(n))
    s = 1j * w
    H = np.polyval(spec["num"], s) / np.polyval(spec["den"], s) * np.exp(-spec["delay"] * s)
    coh = np.full(len(w), float(spec.get("coherence", 1.0)))
    return FrequencyData(w, H, coh, output=spec.get("output", "q"))


def _mismatch(spec: dict) -> Mismatch:
    w = np.asarray(spec["omega"], float)
    return Mismatch(w, np.broadcast_to(np.asarray(spec["dgain_db"], float), w.shape),
                    np.broadcast_to(np.asarray(spec["dphase_deg"], float), w.shape))


@pytest.mark.parametrize(("criterion", "case"), ALL, ids=[f"{c}: {k['name']}" for c, k in ALL])
def test_case(criterion: str, case: dict) -> None:
    inputs = CriterionInputs(
        params={k: tuple(v) if isinstance(v, list) else v
                for k, v in case.get("params", {}).items()},
        n_alpha=case.get("n_alpha"),
        V_tas_mps=case.get("V_tas_mps"),
        response=_response(case["response"]) if "response" in case else None,
        mismatch=_mismatch(case["mismatch"]) if "mismatch" in case else None,
        subject="case",
    )
    bset = load_boundaries(case.get("boundary_sets", DEFAULT_SETS), case.get("overrides"))
    v = evaluate(criterion, inputs, Options(**case.get("options", {})), bset, id="c1")
    exp = case["expect"]
    assert v.id == "c1" and v.criterion == criterion
    assert v.evaluated is exp.get("evaluated", True), v.reason
    if not v.evaluated:
        assert v.passed is False and v.reason
    if "passed" in exp:
        assert v.passed is exp["passed"], v.reason
    if "level" in exp:
        want = exp["level"]
        assert v.level == (BEYOND_LEVEL_3 if want == 4 else want), v.reason
    if "level_uncertain" in exp:
        assert v.level_uncertain is exp["level_uncertain"]
    if "margin" in exp:
        assert v.margin == pytest.approx(exp["margin"], rel=case.get("rel", 1e-9), abs=1e-9)
        assert v.margin_units
    if "reason_contains" in exp:
        assert exp["reason_contains"] in v.reason
    if "boundary_set" in exp:
        assert exp["boundary_set"] in {b.set for b in v.boundaries}
    if "unverified" in exp:
        assert any(b.confidence == "unverified" for b in v.boundaries) is exp["unverified"]
    if v.evaluated:
        assert v.boundaries and all(b.source and b.confidence for b in v.boundaries)
    rel = case.get("rel", 1e-9)
    for name, want in case.get("values", {}).items():
        assert v.values[name] == pytest.approx(want, rel=rel, abs=1e-12), name
