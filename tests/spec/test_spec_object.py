"""The validated Spec: values, lines, digest, immutability, helpers."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError
from spec_helpers import VALID, line_with, mutate, write_campaign

from fqcheck.errors import DataError
from fqcheck.spec import json_schema, load_spec
from fqcheck.spec.schema import FileDataset, ModelDataset, SimulateDataset


def test_values_and_defaults(tmp_path: Path) -> None:
    spec = load_spec(write_campaign(tmp_path))
    assert spec.fqcheck == 1 and spec.title == "Test campaign"
    assert spec.data_date == "2024-03-01"  # not converted to a date
    assert isinstance(spec.datasets["orig"], FileDataset)
    assert isinstance(spec.datasets["design"], ModelDataset)
    assert isinstance(spec.datasets["sim"], SimulateDataset)
    orig = spec.datasets["orig"]
    assert isinstance(orig, FileDataset)
    assert orig.channels["q"].delay == 0.02 and orig.channels["F"].scale == 1.0
    assert orig.segments == [(0.0, 1.0), (1.5, 1.9)]
    assert spec.settings.coherence_threshold == 0.6 and spec.settings.aircraft_class == "III"
    assert [c.id for c in spec.checks] == ["muad:f1", "cap:r2"]
    assert spec.comparisons[0].id == "redesign_transparency:f1:f2"
    assert spec.fits["f2"].response_ids == ("r1", "r3")
    assert spec.fit_order == ("f1", "f2")
    assert spec.channels_of("sim") == ("F", "y")


def test_lines_digest_and_path(tmp_path: Path) -> None:
    path = write_campaign(tmp_path)
    spec = load_spec(path)
    assert spec.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()
    assert spec.text == VALID and spec.path == path.absolute()
    assert spec.line_of("datasets.orig.channels.q.column") == line_with(VALID, "q: {column")
    assert spec.line_of("datasets.orig.segments[1]") == line_with(VALID, "segments:")
    assert spec.line_of("datasets.orig.segments.1") == line_with(VALID, "segments:")
    assert spec.line_of("checks[1].criterion") == line_with(VALID, "criterion: cap")
    assert spec.line_of("settings.cost") is None  # a default, not in the file
    assert spec.nearest_line("datasets.orig.channels.q.nothing") == line_with(VALID, "q: {col")


def test_immutable(tmp_path: Path) -> None:
    spec = load_spec(write_campaign(tmp_path))
    with pytest.raises(ValidationError):
        spec.title = "changed"  # type: ignore[misc]
    with pytest.raises(ValidationError):
        spec.fits["f1"].range = (1.0, 2.0)  # type: ignore[misc]


def test_cost_and_omega_merge(tmp_path: Path) -> None:
    spec = load_spec(write_campaign(tmp_path))
    cost = spec.cost_for("f1")
    assert (cost.convention, cost.K) == ("seed", 0.0175)
    assert spec.cost_for("f2") == spec.settings.cost
    grid = spec.omega_for("r2")
    assert (grid.min, grid.max, grid.points_per_decade) == (0.1, 50.0, 30)


def test_state_space_to_transfer_function(tmp_path: Path) -> None:
    spec = load_spec(write_campaign(tmp_path))
    ss = spec.datasets["ss"]
    assert isinstance(ss, ModelDataset)
    tf = ss.model.transfer_function()  # x' = -x + u, y = 2x: H = 2 / (s + 1)
    w = np.array([0.1, 1.0, 10.0])
    np.testing.assert_allclose(tf.evaluate(w), 2.0 / (1j * w + 1.0), rtol=1e-12)


def test_standard_flight_phase_and_class(tmp_path: Path) -> None:
    from fqcheck.criteria.inputs import FLIGHT_PHASES
    from fqcheck.spec.schema.settings import PHASES_BY_CATEGORY

    spec = load_spec(write_campaign(tmp_path))
    assert spec.settings.standard == "MIL-STD-1797A" and spec.settings.flight_phase is None
    text = write_campaign(tmp_path).read_text().replace(
        "title: Test campaign", "title: Test campaign\nsettings: {standard: MIL-F-8785C, "
        "flight_phase: PA, aircraft_class: II-L}")
    (tmp_path / "campaign" / "specs" / "s.yaml").write_text(text)
    spec = load_spec(tmp_path / "campaign" / "specs" / "s.yaml")
    assert (spec.settings.standard, spec.settings.flight_phase, spec.settings.category,
            spec.settings.aircraft_class) == ("MIL-F-8785C", "PA", "C", "II-L")
    # the schema's phases are the criteria's
    assert {p: c for c, ps in PHASES_BY_CATEGORY.items() for p in ps} == FLIGHT_PHASES


def test_json_schema_lists_sections() -> None:
    schema = json_schema()
    assert {"fqcheck", "title", "datasets", "fits", "checks"} <= set(schema["properties"])
    assert set(schema["required"]) == {"fqcheck", "title", "datasets"}


def test_read_dataset_and_locate_data_errors(tmp_path: Path) -> None:
    spec = load_spec(write_campaign(tmp_path))
    th = spec.read_dataset("orig")
    # segments [0, 1] and [1.5, 1.9] at 50 Hz: 51 + 21 samples, q delayed by one sample
    assert th.segments == ((0, 51), (51, 72))
    assert th.sample_rate_hz == pytest.approx(50.0)
    np.testing.assert_allclose(th["q"][:3], [3.0, 6.0, 9.0])
    text = mutate("q: {column: q,", "q: {column: qq,")
    spec = load_spec(write_campaign(tmp_path, text))
    with pytest.raises(DataError) as exc:
        spec.read_dataset("orig")
    err = exc.value
    assert err.file == str(spec.path) and err.key == "datasets.orig.channels.q.column"
    assert err.line == line_with(text, "qq")
    assert "no column 'qq'" in str(err) and "../data/orig.csv" in str(err)
    assert "did you mean 'q'?" in str(err)
