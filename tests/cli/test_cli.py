"""The CLI contract of architecture.md: exit codes and one-line messages."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from fqcheck import cli
from fqcheck.criteria.inputs import Options
from fqcheck.errors import RenderingBugError, SpecError

MODEL_SPEC = {
    "fqcheck": 1,
    "title": "feel system model",
    "datasets": {"col": {"model": {"num": [41.616], "den": [1, 16.728, 416.16],
                                   "delay": 0.01}}},
    "responses": {"col": {"dataset": "col"}},
    "fits": {"col": {"response": "col", "form": "second_order", "range": [0.3, 30]}},
    "checks": [{"criterion": "equivalent_time_delay", "fit": "col"}],
}


def _spec(tmp_path: Path, doc: dict) -> Path:
    path = tmp_path / "specs" / "s.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_run_passes_and_writes_the_three_files(tmp_path: Path, capsys) -> None:
    out = tmp_path / "out"
    assert cli.main(["run", str(_spec(tmp_path, MODEL_SPEC)), "--out", str(out)]) == 0
    assert {p.name for p in out.iterdir()} == {".fqcheck-report", "report.pdf", "report.html",
                                              "results.json"}
    results = json.loads((out / "results.json").read_text())
    assert results["verdict"] == "pass"
    # the model's own parameters: zeta 0.41, omega 20.4 rad/s, delay 0.01 s (Level 1)
    assert results["fits"]["col"]["params"]["omega"]["value"] == pytest.approx(20.4, rel=1e-6)
    assert results["checks"][0]["level"] == 1
    # no muad check named, yet every fit's mismatch is tested: a fit of its own form is inside
    assert results["fits"]["col"]["muad"]["inside"] is True
    assert capsys.readouterr().out.startswith("PASS:")


def test_a_failed_check_is_exit_1_with_the_report_written(tmp_path: Path) -> None:
    doc = json.loads(json.dumps(MODEL_SPEC))
    doc["datasets"]["col"]["model"]["delay"] = 0.15  # Level 2 equivalent delay
    out = tmp_path / "out"
    assert cli.main(["run", str(_spec(tmp_path, doc)), "--out", str(out)]) == 1
    results = json.loads((out / "results.json").read_text())
    assert results["checks"][0]["level"] == 2 and results["verdict"] == "fail"


def test_validate_schema_and_criteria(tmp_path: Path, capsys) -> None:
    assert cli.main(["validate", str(_spec(tmp_path, MODEL_SPEC))]) == 0
    out = capsys.readouterr().out
    assert "valid as a spec (1 dataset, 1 response, 1 fit" in out
    quick_look = Path(__file__).resolve().parents[2] / "specs" / "717_quick_look.yaml"
    assert cli.main(["validate", str(quick_look)]) == 0
    assert "1 dataset, 1 response, 1 fit, 2 checks, 0 comparisons, 1 timing check)" in (
        capsys.readouterr().out)
    assert cli.main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert "datasets" in schema["properties"]
    assert cli.main(["criteria"]) == 0
    listing = capsys.readouterr().out
    for cid in ("cap", "muad", "bandwidth", "equivalent_time_delay", "spiral"):
        assert cid in listing


def test_a_broken_template_is_an_internal_error_not_bad_input(tmp_path: Path, capsys,
                                                             monkeypatch) -> None:
    def broken(model):  # type: ignore[no-untyped-def]
        raise RenderingBugError("report template report.html.j2 failed: boom")

    monkeypatch.setattr("fqcheck.report.html.render_template", broken)
    out = tmp_path / "out"
    assert cli.main(["run", str(_spec(tmp_path, MODEL_SPEC)), "--out", str(out)]) == 3
    assert "internal error" in capsys.readouterr().err
    assert not out.exists()


def test_criterion_option_of_the_wrong_type_is_a_spec_error() -> None:
    with pytest.raises(SpecError, match="must be a number") as err:
        Options(pilot_delay_s="low")  # type: ignore[arg-type]
    assert err.value.key == "pilot_delay_s"


def test_a_fit_range_outside_the_data_says_so(tmp_path: Path, capsys) -> None:
    doc = json.loads(json.dumps(MODEL_SPEC))
    doc["fits"]["col"]["range"] = [100, 300]
    assert cli.main(["run", str(_spec(tmp_path, doc)), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert "fits.col.range" in err and "lies outside the response's band" in err
    assert len(err.splitlines()) == 1


@pytest.mark.parametrize("standard", ["MIL-STD-1797A", "MIL-F-8785C"])
def test_criteria_lists_every_boundary_with_document_edition_and_paragraph(
        standard: str, capsys) -> None:
    from fqcheck.criteria.boundaries import default_boundaries

    assert cli.main(["criteria", "--standard", standard, "--sources"]) == 0
    listing = capsys.readouterr().out
    bset = default_boundaries(standard)
    for ref in bset.entries.values():
        assert f"  {ref.name} = " in listing
        assert f"{ref.document} ({ref.edition}) {ref.ref}" in listing, ref.name
        for alt in ref.alternatives:
            assert f"alternative {alt.variant!r}" in listing
    winner = "MIL-STD-1797A" if standard == "MIL-STD-1797A" else "MIL-F-8785C"
    zeta_b3 = listing.split("  cap.B.level_3.zeta_sp = ")[1].split("\n  cap.")[0]
    assert zeta_b3.split("\n")[1].strip().startswith(winner)
    assert "[UNVERIFIED: advisory]" in listing and "Regan:" in listing
    assert cli.main(["criteria", "--criterion", "dutch_roll"]) == 0
    one = capsys.readouterr().out
    assert "dutch_roll.CO.IV.level_1.zeta_d" in one and "cap.A.level_1.cap" not in one
    assert cli.main(["criteria", "--criterion", "nope"]) == 2
