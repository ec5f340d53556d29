"""A test matrix reproduces a campaign written out in full.

tests/matrix/717_column.yaml is specs/717_column.yaml as channel sets, dataset defaults and
a test matrix (one row per test point, the rules once).  Truth: the explicit spec itself;
both runs must give the same results.json, number for number, except what names the spec
(path, sha256) and the data files as each spec writes their paths (the same bytes: the
sha256 of every input agrees).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from fqcheck import api

ROOT = Path(__file__).resolve().parents[2]
MATRIX = Path(__file__).with_name("717_column.yaml")


def _results(spec: Path, out: Path) -> dict[str, Any]:
    api.run(spec, out=out)
    data: dict[str, Any] = json.loads((out / "results.json").read_text())
    data.pop("spec")
    data.pop("run")  # when and from which commit, and whether this spec file is modified
    for f in data["inputs"]:
        f["path"] = Path(f["path"]).name
    for d in data["datasets"].values():
        if isinstance(d.get("source"), str):
            d["source"] = Path(d["source"]).name
    return data


@pytest.mark.skipif(not (ROOT / "specs" / "717_column.yaml").exists(), reason="no 717 spec")
def test_matrix_form_gives_the_explicit_campaigns_results(tmp_path: Path) -> None:
    explicit = _results(ROOT / "specs" / "717_column.yaml", tmp_path / "explicit")
    matrix = _results(MATRIX, tmp_path / "matrix")
    assert matrix.keys() == explicit.keys()
    for key in explicit:
        assert matrix[key] == explicit[key], key
    lines = [n for n in (len(p.read_text().splitlines()) for p in
                         (ROOT / "specs" / "717_column.yaml", MATRIX))]
    assert lines[1] <= 0.4 * lines[0], lines  # 58 lines against 164 (Dec 2026)
