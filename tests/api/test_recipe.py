"""The notebook recipe of docs/api.md gives the report's numbers exactly.

The recipe's blocks are executed as written; the same dataset, response and fit written
as a spec go through `fqcheck.run` (the CLI's path) with a report.  Every parameter value,
standard error and the cost must be equal: bit for bit against the Results, and to the
digits results.json keeps (round_sig) against the report file.  The library path without
``include=`` interpolates between grid points; it is shown to move zeta by a large part of
its standard error (0.9 of it on this record), which is why the recipe includes the cost
frequencies.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

import fqcheck
from fqcheck.freqresp import identify
from fqcheck.loes import fit
from fqcheck.report.json_out import round_sig
from tests.docs.test_doc_blocks import blocks

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def recipe() -> dict[str, Any]:
    ns: dict[str, Any] = {}
    import os

    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        for line, info, code in blocks(ROOT / "docs" / "api.md"):
            if info and info[0] == "python" and "norun" not in info and "history" in code:
                exec(compile(code, f"api.md:{line}", "exec"), ns)
    finally:
        os.chdir(cwd)
    return ns


def test_recipe_gives_the_reports_numbers(recipe: dict[str, Any], tmp_path: Path) -> None:
    spec = {
        "fqcheck": 1, "title": "The recipe as a spec", "settings": {"cost": {"convention": "seed"}},
        "datasets": {"orig_cruise": {
            "file": str(ROOT / "examples" / "717_column" / "orig_cruise.csv"),
            "sample_rate_hz": 50, "segments": [[2.0, 125.7], [133.7, 256.4]],
            "channels": {"Fcc": {"column": "col_force", "units": "lb"},
                         "dcc": {"column": "col_pos", "units": "in"}}}},
        "responses": {"col_orig_cruise": {"dataset": "orig_cruise", "input": "Fcc",
                                          "output": "dcc"}},
        "fits": {"col_orig_cruise": {"response": "col_orig_cruise", "form": "second_order",
                                     "range": [0.3, 30]}},
        "allow_outside_paths": True,
    }
    results = fqcheck.run(spec, out=tmp_path / "report", base_dir=tmp_path)
    report = json.loads((tmp_path / "report" / "results.json").read_text())
    mine, theirs = recipe["col"], results.fits["col_orig_cruise"]
    assert mine.cost == theirs.cost
    for name, p in theirs.params.items():
        q = mine.params[name]
        assert (q.value, q.stderr, q.units) == (p.value, p.stderr, p.units), name
        rep = report["fits"]["col_orig_cruise"]["params"][name]
        assert round_sig(q.value) == rep["value"], name
        assert (p.fixed or round_sig(q.stderr) == rep["stderr"]), name
    assert round_sig(mine.cost) == report["fits"]["col_orig_cruise"]["cost"]
    assert not any("interpolated" in w for w in mine.warnings)


def test_without_the_cost_frequencies_the_fit_interpolates(recipe: dict[str, Any]) -> None:
    fr = identify(recipe["history"], "Fcc", "dcc")
    off = fit(fr, "second_order", (0.3, 30), convention=recipe["seed"])
    zeta, zeta_off = recipe["col"].params["zeta"], off.params["zeta"]
    assert abs(zeta_off.value - zeta.value) > 0.5 * zeta.stderr
    assert any("not on the response's grid" in w for w in off.warnings)
