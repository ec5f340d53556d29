"""One parametrised test over every criterion's case file (tests/criteria/cases/*.yaml).

A case gives plain inputs (params, n_alpha, V_tas_mps, a response as a transfer function
with delay, or mismatch arrays), options (``standard`` picks the edition), optional boundary
sets / overrides, and what the Verdict must say. A ``region_point: [x, y]`` case instead
places a point in the criterion's shipped Level regions (``<criterion>...level_n.region``)
or, with ``region: <key>``, in that one region (pass/fail). The expected numbers come from
the source tables the boundary files cite (each file's header says which) or from closed
forms noted there; every corrected or added number has a case at, just inside and just
outside it.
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
from fqcheck.criteria._common import as_polygon, point_in_polygon, polygon_level, polygon_regions
from fqcheck.criteria.boundaries import edition_sets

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


def test_case_names_are_unique() -> None:
    names = [f"{c}: {k['name']}" for c, k in ALL]
    assert len(names) == len(set(names))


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


def _level(want: int | None) -> int | None:
    return BEYOND_LEVEL_3 if want == 4 else want


@pytest.mark.parametrize(("criterion", "case"), ALL, ids=[f"{c}: {k['name']}" for c, k in ALL])
def test_case(criterion: str, case: dict) -> None:
    options = Options(**case.get("options", {}))
    sets = case.get("boundary_sets", edition_sets(options.standard))
    bset = load_boundaries(sets, case.get("overrides"))
    exp = case["expect"]
    if "region_point" in case:
        x, y = case["region_point"]
        if "region" in case:
            assert point_in_polygon(x, y, as_polygon(bset.entries[case["region"]])) \
                is exp["passed"]
        else:
            regions = polygon_regions(bset, criterion, options)
            assert polygon_level(x, y, regions) == _level(exp["level"])
        return
    inputs = CriterionInputs(
        params={k: tuple(v) if isinstance(v, list) else v
                for k, v in case.get("params", {}).items()},
        n_alpha=case.get("n_alpha"),
        V_tas_mps=case.get("V_tas_mps"),
        response=_response(case["response"]) if "response" in case else None,
        mismatch=_mismatch(case["mismatch"]) if "mismatch" in case else None,
        subject="case",
    )
    v = evaluate(criterion, inputs, options, bset, id="c1")
    assert v.id == "c1" and v.criterion == criterion
    assert v.evaluated is exp.get("evaluated", True), v.reason
    if not v.evaluated:
        assert v.passed is False and v.reason
    if "passed" in exp:
        assert v.passed is exp["passed"], v.reason
    if "level" in exp:
        assert v.level == _level(exp["level"]), v.reason
    if "level_uncertain" in exp:
        assert v.level_uncertain is exp["level_uncertain"]
    if "margin" in exp:
        assert v.margin == pytest.approx(exp["margin"], rel=case.get("rel", 1e-9), abs=1e-9)
        assert v.margin_units
    if "reason_contains" in exp:
        assert exp["reason_contains"] in v.reason
    if "boundary_set" in exp:
        assert exp["boundary_set"] in {b.set for b in v.boundaries}
    if "source_contains" in exp:
        assert any(exp["source_contains"] in b.source for b in v.boundaries), v.boundaries
    if "unverified" in exp:
        assert any(b.confidence == "unverified" for b in v.boundaries) is exp["unverified"]
    if "advisory" in exp:
        assert v.advisory is exp["advisory"], v.reason
        assert v.fails_claim is (not v.passed and not exp["advisory"])
    if "boundary_confidence" in exp:
        assert v.boundary_confidence == exp["boundary_confidence"], v.reason
    if "alternatives" in exp:  # {variant: Level (or pass/fail) it would give}; {} = none
        got = {a.variant: (a.level if a.level is not None else a.passed)
               for a in v.alternatives}
        assert got == {k: _level(w) if isinstance(w, int) and not isinstance(w, bool) else w
                       for k, w in exp["alternatives"].items()}, v.reason
    if v.evaluated:
        assert v.boundaries and all(b.source and b.confidence for b in v.boundaries)
    rel = case.get("rel", 1e-9)
    for name, want in case.get("values", {}).items():
        assert v.values[name] == pytest.approx(want, rel=rel, abs=1e-12), name
