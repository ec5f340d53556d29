"""Every case of the bad-input corpus through the real CLI: exit 2, one located line on
stderr, no traceback, nothing written (the previous report byte-identical)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from bad_inputs.corpus import PREVIOUS_REPORT, build, judge, load_cases, snapshot
from fqcheck import cli

CASES = load_cases()
SUBPROCESS_CASES = ("yaml_python_tag_never_executed", "nan_in_channel", "out_under_a_regular_file")


def test_corpus_size() -> None:
    assert len(CASES) >= 40
    kinds = {c["id"].split("_")[0] for c in CASES}
    assert {"yaml", "spec", "data", "fit", "inline", "out"} <= kinds


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_bad_input(case: dict, tmp_path: Path, capsys: pytest.CaptureFixture[str],
                   monkeypatch: pytest.MonkeyPatch) -> None:
    built = build(case, tmp_path)
    if built.needs_non_root and os.geteuid() == 0:
        pytest.skip("chmod 000 does not stop root from reading; the directory-in-place-of-a-"
                    "file case covers an unopenable data file")
    monkeypatch.chdir(tmp_path)  # a default reports/<stem>/ would land here, and be seen
    before = snapshot(tmp_path)
    rc = cli.main(built.argv)
    captured = capsys.readouterr()
    judge(case, built, rc, captured.out, captured.err)
    after = snapshot(tmp_path)
    assert sorted(after) == sorted(before), "the run added or removed files"
    changed = [p for p in before if before[p] != after[p]]
    assert not changed, f"the run changed {changed}"
    for name, data in PREVIOUS_REPORT.items():
        assert (built.out / name).read_bytes() == data


@pytest.mark.parametrize("case_id", SUBPROCESS_CASES)
def test_bad_input_subprocess(case_id: str, tmp_path: Path) -> None:
    """The installed entry point, in a fresh interpreter: the same one line, no traceback."""
    case = next(c for c in CASES if c["id"] == case_id)
    built = build(case, tmp_path)
    before = snapshot(tmp_path)
    env = {k: v for k, v in os.environ.items() if k != "FQCHECK_DEBUG"}
    proc = subprocess.run([sys.executable, "-m", "fqcheck.cli", *built.argv], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120, env=env)
    judge(case, built, proc.returncode, proc.stdout, proc.stderr)
    assert snapshot(tmp_path) == before
    assert not (tmp_path / "PWNED").exists() and not (built.campaign / "PWNED").exists()
