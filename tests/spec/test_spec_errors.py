"""Every spec error names the file, the line and the dotted key, on one line."""

from __future__ import annotations

from pathlib import Path

import pytest
from spec_helpers import VALID, line_with, mutate, write_campaign

from fqcheck.errors import SpecError
from fqcheck.spec import load_spec

# (old, new, key, fragment on the expected line, message part, hint part or None)
CASES = [
    ("title: Test campaign", "titel: Test campaign", "titel", "titel:", "unknown key 'titel'",
     "did you mean 'title'?"),
    ("F: {column: force, units: lb}", "F: {column: force, unit: lb}",
     "datasets.orig.channels.F.unit",
     "unit: lb", "unknown key 'unit'", "did you mean 'units'?"),
    ("    sample_rate_hz: 50", "    sample_rate: 50", "datasets.orig.sample_rate",
     "sample_rate:", "unknown key", "did you mean 'sample_rate_hz'?"),
    ("fqcheck: 1", "fqcheck: 2", "fqcheck", "fqcheck:", "version 2 is not supported", None),
    ("title: Test campaign\n", "", "title", "fqcheck:", "required key 'title' is missing", None),
    ("  r1: {dataset: orig, input: F, output: d}", "  r1: {dataset: orig, input: F, output: dd}",
     "responses.r1.output", "r1:", "no channel 'dd'", "did you mean 'd'?"),
    ("  r1: {dataset: orig,", "  r1: {dataset: orgi,", "responses.r1.dataset", "r1:",
     "no dataset 'orgi'", "did you mean 'orig'?"),
    ("    range: [0.3, 30]", "    range: [30, 0.3]", "fits.f1.range", "[30, 0.3]", "lo < hi", None),
    ("    range: [0.3, 30]", "    range: [0.3]", "fits.f1.range", "[0.3]", "pair", None),
    ("    range: [0.3, 30]", "    range: [0, 30]", "fits.f1.range[0]", "[0, 30]",
     "greater than or equal to 0.000001", None),
    ("    fixed: {zeta: fits.f1.zeta}", "    fixed: {zeta: fits.f2.zeta}", "fits.f2.fixed.zeta",
     "fits.f2.zeta", "its own result", None),
    ("    fixed: {omega: phugoid.ph.omega, tau: 0}", "    fixed: {omega: fits.f2.omega, tau: 0}",
     "fits.f2.fixed.zeta", "fits.f1.zeta", "circular reference", None),
    ("    fixed: {omega: phugoid.ph.omega, tau: 0}",
     "    fixed: {omega: phugoid.phx.omega, tau: 0}", "fits.f1.fixed.omega", "phugoid.phx",
     "no phugoid identification 'phx'", "did you mean 'ph'?"),
    ("    fixed: {omega: phugoid.ph.omega, tau: 0}", "    fixed: {omega: fast, tau: 0}",
     "fits.f1.fixed.omega", "fast", "neither a number nor a reference", "phugoid.<id>"),
    ("    model: {num: [1], den: [1, 2, 1], delay: 0.1}",
     "    model: {num: [1], den: [1, 2, 1], delay: -0.1}", "datasets.design.model.delay",
     "delay: -0.1", "greater than or equal to 0", None),
    ("    model: {num: [1], den: [1, 2, 1], delay: 0.1}",
     "    model: {num: [1], den: [1, 2, 1], delay: .nan}", "datasets.design.model.delay",
     ".nan", "finite", None),
    ("    model: {num: [1], den: [1, 2, 1], delay: 0.1}",
     "    model: {num: [1], den: [0, 0], delay: 0.1}", "datasets.design.model.den",
     "den: [0, 0]", "non-zero", None),
    ("    model: {A: [[-1]], B: [[1]], C: [[2]], D: [[0]]}",
     "    model: {A: [[-1]], B: [[1]], C: [[2]], D: [[0]], output: 3}", "datasets.ss.model",
     "output: 3", "out of range", None),
    ("    file: ../data/orig.csv", "    file: ../data/orig.csv\n    model: {num: [1], den: [1]}",
     "datasets.orig", "  orig:", "exactly one of file, model, simulate", None),
    ("    file: ../data/orig.csv", "    file: ../../elsewhere.csv", "datasets.orig.file",
     "elsewhere", "outside the campaign directory", "allow_outside_paths"),
    ("    file: ../data/orig.csv", "    file: ../data/missing.csv", "datasets.orig.file",
     "missing.csv", "does not exist", None),
    ("    file: ../data/orig.csv", "    file: ../data/orig.txt", "datasets.orig.file",
     "orig.txt", "format", "format: csv"),
    ("  r2: {dataset: design, omega: {min: 0.1}}", "  r2: {dataset: design, input: F}",
     "responses.r2.input", "r2:", "analytic model", None),
    ("  r2: {dataset: design, omega: {min: 0.1}}", "  r2: {dataset: design, omega: {min: 99}}",
     "responses.r2.omega", "r2:", "min < max", None),
    ("    segments: [[0, 1], [1.5, 1.9]]", "    segments: [[0, 1], [0.5, 1.9]]",
     "datasets.orig.segments", "segments:", "overlap", None),
    ("  - {criterion: muad, fit: f1}",
     "  - {criterion: muad, fit: f1}\n  - {criterion: muad, fit: f1}",
     "checks[1].id", "  - {criterion: muad, fit: f1}\n", "used twice", "explicit"),
    ("  - {criterion: muad, fit: f1}", "  - {criterion: muad}", "checks[0]", "{criterion: muad}",
     "exactly one of 'fit' or 'response'", None),
    ("  - {criterion: muad, fit: f1}", "  - {criterion: muad, fit: f9}", "checks[0].fit",
     "fit: f9", "no fit 'f9'", None),
    ("  - {kind: redesign_transparency", "  - {kind: redesign_transparence",
     "comparisons[0].kind", "redesign_transparence", "must be 'redesign_transparency'",
     "did you mean 'redesign_transparency'?"),
    ("baseline: f1, candidate: f2", "baseline: f1, candidate: f3", "comparisons[0].candidate",
     "candidate: f3", "no fit or response 'f3'", None),
    ("  orig:", "  orig.x:", "datasets", "  orig.x:", "invalid id 'orig.x'", None),
    ("title: Test campaign", "title: Test campaign\nsettings: {cost: {convention: sead}}",
     "settings.cost.convention", "sead", "must be 'seed'", "did you mean 'seed'?"),
    ("title: Test campaign", "title: Test campaign\nsettings: {standard: MIL-F-8785B}",
     "settings.standard", "MIL-F-8785B", "must be 'MIL-STD-1797A' or 'MIL-F-8785C'", None),
    ("title: Test campaign", "title: Test campaign\nsettings: {category: A, flight_phase: PA}",
     "settings", "settings:", "flight_phase PA is Category C, but category is A", None),
    ("title: Test campaign", "title: Test campaign\nsettings: {aircraft_class: II-X}",
     "settings.aircraft_class", "II-X", "'II-C'", None),
    ("  - {criterion: muad, fit: f1}",
     "  - {criterion: muad, fit: f1, category: B, flight_phase: CO}", "checks[0]",
     "{criterion: muad", "flight_phase CO is Category A, but category is B", None),
    ("    cost: {K: 0.0175}", "    cost: {K: 0.0175, n_points: 1.5}", "fits.f1.cost.n_points",
     "n_points", "valid integer", None),
    ("    form: [second_order, second_order]", "    form: [second_order]", "fits.f2",
     "  f2:", "1 forms for 2 responses", None),
    ("    response: r1\n", "    response: r1\n    responses: [r1]\n", "fits.f1", "  f1:",
     "exactly one of 'response'", None),
    ("input: {dataset: orig, channel: F}", "input: {dataset: orig, channel: FF}",
     "datasets.sim.simulate.input.channel", "channel: FF", "no channel 'FF'", "did you mean 'F'?"),
    ("model: {num: [1], den: [1, 1]}", "model: {num: [1, 0, 0], den: [1, 1]}",
     "datasets.sim.simulate", "simulate:", "improper", None),
    ("  ph: {dataset: orig, channel: q, release: 0.5}",
     "  ph: {dataset: orig, channel: q, release: 0.5, end: 0.2}", "phugoid.ph", "ph:",
     "must be after release", None),
    ("    condition: {config: cruise,", "    condition: {config: [cruise],",
     "datasets.orig.condition.config", "condition:", "must be a number or a string", None),
    ("F: {column: force, units: lb}", "F: {column: force, units: lb, scale: true}",
     "datasets.orig.channels.F.scale", "scale: true", "valid number", None),
    ("    channels:\n", "    channels: {}\n    old_channels:\n", "datasets.orig.channels",
     "channels: {}", "at least 1", None),
]


@pytest.mark.parametrize(("old", "new", "key", "fragment", "message", "hint"), CASES,
                         ids=[c[2] + ":" + c[4][:20] for c in CASES])
def test_error_is_located(tmp_path: Path, old: str, new: str, key: str, fragment: str,
                          message: str, hint: str | None) -> None:
    text = mutate(old, new)
    spec = write_campaign(tmp_path, text)
    with pytest.raises(SpecError) as exc:
        load_spec(spec)
    err = exc.value
    assert err.file == str(spec)
    assert err.key == key
    first = fragment.rstrip("\n")
    expected_line = line_with(text, first) if "\n" not in fragment else (
        line_with(text, first) + 1)
    assert err.line == expected_line, str(err)
    assert message in err.message, str(err)
    if hint is not None:
        assert err.hint is not None and hint in err.hint, str(err)
    s = str(err)
    assert "\n" not in s and s.startswith(f"{spec}:{expected_line}: {key}: ")


def test_several_errors_say_how_many_more(tmp_path: Path) -> None:
    text = mutate("    range: [0.3, 30]", "    range: [30, 0.3]\n    colour: red")
    spec = write_campaign(tmp_path, text)
    with pytest.raises(SpecError, match=r"and 1 more error"):
        load_spec(spec)


def test_known_forms_and_criteria_hooks(tmp_path: Path) -> None:
    forms = {"second_order": ("K", "zeta", "omega", "tau")}
    spec = write_campaign(tmp_path)
    assert load_spec(spec, known_forms=forms, known_criteria=["muad", "cap"]).title
    with pytest.raises(SpecError) as exc:
        load_spec(spec, known_criteria=["muad", "cape"])
    assert exc.value.key == "checks[1].criterion" and "did you mean 'cape'" in str(exc.value)
    text = mutate("    form: second_order", "    form: second_ordre")
    spec = write_campaign(tmp_path, text)
    with pytest.raises(SpecError) as exc:
        load_spec(spec, known_forms=forms)
    assert (exc.value.key, exc.value.line) == ("fits.f1.form", line_with(text, "second_ordre"))
    assert "did you mean 'second_order'" in str(exc.value)
    text = mutate("fixed: {omega: phugoid.ph.omega, tau: 0}",
                  "fixed: {omega: phugoid.ph.omega, tua: 0}")
    spec = write_campaign(tmp_path, text)
    with pytest.raises(SpecError) as exc:
        load_spec(spec, known_forms=forms)
    assert exc.value.key == "fits.f1.fixed.tua" and "did you mean 'tau'" in str(exc.value)


def test_outside_paths_allowed_when_asked(tmp_path: Path) -> None:
    outside = tmp_path / "elsewhere.csv"
    outside.write_text("time,force,pos,q\n0,1,2,3\n0.02,1,2,3\n")
    text = mutate("    file: ../data/orig.csv", "    file: ../../elsewhere.csv")
    text = mutate("title: Test campaign", "title: Test campaign\nallow_outside_paths: true", text)
    spec = write_campaign(tmp_path, text)
    assert load_spec(spec).data_path("orig") == outside
    assert VALID  # the unmodified text is used by other tests
