"""Fixtures of the killed-run and interrupt tests: a previous report to keep intact."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from fqcheck import cli
from tests.reliability.reports import SPEC, is_complete, report_files


@pytest.fixture(scope="module")
def first_report(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """The previous report: one real run, copied into each test's directory."""
    root = tmp_path_factory.mktemp("first")
    spec = root / "specs" / "k.yaml"
    spec.parent.mkdir()
    spec.write_text(SPEC)
    out = root / "out"
    assert cli.main(["run", str(spec), "--out", str(out)]) == cli.EXIT_PASS
    assert is_complete(report_files(out))
    return spec, out


@pytest.fixture()
def campaign(first_report: tuple[Path, Path], tmp_path: Path) -> tuple[Path, Path]:
    spec = tmp_path / "specs" / "k.yaml"
    spec.parent.mkdir()
    spec.write_text(SPEC)
    shutil.copytree(first_report[1], tmp_path / "out")
    return spec, tmp_path / "out"
