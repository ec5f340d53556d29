"""The output rule: fqcheck replaces ``--out`` only when it is absent, empty, or holds an
fqcheck report and nothing else; whatever else is there is never lost (exit 2)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from fqcheck import cli, pipeline
from fqcheck.report.atomic import MARKER
from tests.reliability.model_spec import model_spec

REPORT = ("report.pdf", "report.html", "results.json")


def _spec(tmp_path: Path) -> Path:
    spec = tmp_path / "specs" / "s.yaml"
    spec.parent.mkdir(parents=True, exist_ok=True)
    spec.write_text(model_spec("Output rule"))
    return spec


def _run(tmp_path: Path, out: Path, capsys: pytest.CaptureFixture[str]) -> tuple[int, str]:
    rc = cli.main(["run", str(_spec(tmp_path)), "--out", str(out)])
    return rc, capsys.readouterr().err


def test_absent_empty_and_own_report_are_replaced(tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    assert _run(tmp_path, out, capsys) == (cli.EXIT_PASS, "")  # absent
    assert sorted(p.name for p in out.iterdir()) == sorted((MARKER, *REPORT))
    assert _run(tmp_path, out, capsys) == (cli.EXIT_PASS, "")  # its own report
    empty = tmp_path / "empty"
    empty.mkdir()
    assert _run(tmp_path, empty, capsys) == (cli.EXIT_PASS, "")


def test_a_report_from_before_the_marker_is_replaced(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    _run(tmp_path, out, capsys)
    (out / MARKER).unlink()  # as an older fqcheck wrote it
    assert _run(tmp_path, out, capsys) == (cli.EXIT_PASS, "")
    assert (out / MARKER).is_file()


@pytest.mark.parametrize("files", [
    {"report.pdf": b"%PDF-1.4 my own paper\n"},  # the report's names, not fqcheck's files
    {"results.json": b'{"mine": true}\n', "report.html": b"<p>mine</p>\n"},
    {MARKER: b"x", "flight.csv": b"time,q\n0,1\n"},  # a marker does not license the rest
    {MARKER: b"x", "sub/": b""},
])
def test_anything_else_is_refused_and_kept(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                           files: dict[str, bytes]) -> None:
    out = tmp_path / "out"
    out.mkdir()
    for name, data in files.items():
        if name.endswith("/"):
            (out / name).mkdir()
        else:
            (out / name).write_bytes(data)
    rc, err = _run(tmp_path, out, capsys)
    assert rc == cli.EXIT_BAD_INPUT and len(err.splitlines()) == 1
    assert ": --out: " in err and "which fqcheck did not write" in err
    for name, data in files.items():
        if not name.endswith("/"):
            assert (out / name).read_bytes() == data
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "specs"]


def test_a_link_to_a_report_directory_replaces_its_target(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    real = tmp_path / "real"
    _run(tmp_path, real, capsys)
    link = tmp_path / "link"
    link.symlink_to(real, target_is_directory=True)
    assert _run(tmp_path, link, capsys) == (cli.EXIT_PASS, "")
    assert link.is_symlink() and (real / "report.pdf").is_file()


def test_a_file_that_appears_during_the_run_is_not_lost(
        tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    """The rule is checked again just before the swap."""
    out = tmp_path / "out"
    _run(tmp_path, out, capsys)
    previous = {p.name: p.read_bytes() for p in out.iterdir()}
    real_write = pipeline.write_report

    def write_report(results: Any, tmp: Path, **options: Any) -> None:
        (out / "notes.txt").write_text("written while the report was being drawn\n")
        real_write(results, tmp, **options)

    monkeypatch.setattr(pipeline, "write_report", write_report)
    rc, err = _run(tmp_path, out, capsys)
    assert rc == cli.EXIT_BAD_INPUT and "'notes.txt'" in err
    assert (out / "notes.txt").read_text().startswith("written while")
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.name != "notes.txt"} == previous
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "specs"]
    assert json.loads((out / "results.json").read_text())["verdict"] == "pass"
