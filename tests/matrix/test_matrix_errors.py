"""Errors in a test matrix name the spec file, the line and the generated key, and the
table row (and rule) it came from; channel sets and dataset defaults apply as documented."""

from __future__ import annotations

from pathlib import Path

import pytest

from fqcheck import api
from fqcheck.errors import FqcheckError, SpecError
from tests.reliability.csvgen import corrupted_csv

SPEC = """\
fqcheck: 1
title: Matrix errors
channel_sets:
  feel:
    F: {column: force, units: lbf}
    d: {column: pos, units: in}
dataset_defaults: {sample_rate_hz: 50, channel_set: feel, condition: {site: Edwards}}
test_matrix:
  columns: [id, file, segments, config, test_card, pilot, date]
  points:
    - [tp1, ../data/good.csv, [[1, 29]], cruise, TC-101, A. Pilot, 2024-03-01]
    - [tp2, ../data/good.csv, [[31, 59]], approach, TC-102, B. Pilot, 2024-03-02]
  responses:
    "r_{id}": {input: F, output: d}
  fits:
    "f_{id}": {response: "r_{id}", form: second_order, range: [0.5, 20]}
  checks:
    - {criterion: muad, fit: "f_{id}"}
"""


def _campaign(tmp_path: Path, text: str) -> Path:
    root = tmp_path / "campaign"
    (root / "data").mkdir(parents=True)
    (root / "data" / "good.csv").write_text(corrupted_csv({}))
    (root / "specs").mkdir()
    p = root / "specs" / "m.yaml"
    p.write_text(text)
    return p


def _line(text: str, fragment: str) -> int:
    return next(i for i, ln in enumerate(text.splitlines(), 1) if fragment in ln)


def test_expansion(tmp_path: Path) -> None:
    spec = api.load(_campaign(tmp_path, SPEC))
    ds = spec.datasets["tp2"]
    assert ds.channels["F"].units == "lbf" and ds.sample_rate_hz == 50
    assert ds.segments == [(31.0, 59.0)]
    assert dict(ds.condition) == {"site": "Edwards", "config": "approach",
                                  "test_card": "TC-102", "pilot": "B. Pilot",
                                  "date": "2024-03-02"}
    assert list(spec.responses) == ["r_tp1", "r_tp2"]
    assert spec.fits["f_tp2"].response == "r_tp2"
    assert [c.fit for c in spec.checks] == ["f_tp1", "f_tp2"]
    # generated keys have the lines of their cells and rules
    assert spec.line_of("datasets.tp2.segments") == _line(SPEC, "[tp2,")
    assert spec.line_of("fits.f_tp2.form") == _line(SPEC, '"f_{id}"')
    assert spec.line_of("datasets.tp1.channels.F.units") == _line(SPEC, "F: {column")


def test_a_bad_cell_names_the_generated_key_and_the_row(tmp_path: Path) -> None:
    text = SPEC.replace("[[31, 59]]", "[[59, 31]]")
    with pytest.raises(SpecError) as info:
        api.load(_campaign(tmp_path, text))
    err = info.value
    row = _line(text, "[tp2,")
    assert err.line == row and err.key == "datasets.tp2.segments"
    assert "needs t0 < t1" in err.message
    assert f"(from test_matrix.points[1] (line {row}))" in err.message


def test_a_data_error_in_a_row_is_located_at_the_row(tmp_path: Path) -> None:
    text = SPEC.replace("[[31, 59]]", "[[31, 75]]")  # the record ends at 60 s
    with pytest.raises(FqcheckError) as info:
        api.run(_campaign(tmp_path, text))
    err = info.value
    row = _line(text, "[tp2,")
    assert getattr(err, "line", None) == row, str(err)
    assert "datasets.tp2.segments[0]" in str(err) and "test_matrix.points[1]" in str(err)


def test_a_bad_rule_names_the_rule_and_the_row(tmp_path: Path) -> None:
    text = SPEC.replace("form: second_order", "form: secnd_order")
    with pytest.raises(SpecError) as info:
        api.load(_campaign(tmp_path, text))
    err = info.value
    assert err.key == "fits.f_tp1.form" and err.line == _line(text, '"f_{id}"')
    assert "rule test_matrix.fits.f_{id}" in err.message and "points[0]" in err.message
    assert "second_order" in (err.hint or "")


@pytest.mark.parametrize("old, new, key, message", [
    ("[tp2, ../data/good.csv, [[31, 59]], approach, TC-102, B. Pilot, 2024-03-02]",
     "[tp2, ../data/good.csv]", "test_matrix.points[1]", "one value per column"),
    ('"r_{id}": {input: F, output: d}', '"r_{id}": {input: F, output: d, x: "{sweep}"}',
     "test_matrix.responses.r_{id}.x", "no column 'sweep'"),
    ("channel_set: feel,", "channel_set: fel,", "datasets.tp1.channel_set",
     "no channel set 'fel'"),
    ("F: {column: force, units: lbf}", "F: {column: force, units: lbs_force}",
     "channel_sets.feel.F.units", "unknown unit 'lbs_force'"),
])
def test_located_errors(tmp_path: Path, old: str, new: str, key: str, message: str) -> None:
    text = SPEC.replace(old, new)
    with pytest.raises(SpecError) as info:
        api.load(_campaign(tmp_path, text))
    err = info.value
    assert message in err.message and err.key == key, str(err)
    assert err.line == _line(text, new), str(err)
