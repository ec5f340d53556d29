"""Every case of the bad-input corpus through the real CLI: exit 2, one located line on
stderr, no traceback, nothing written (the previous report byte-identical, nothing new in
the file system root); and ``fqcheck validate --full`` refuses every spec ``run`` refuses,
with the same line."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from bad_inputs.corpus import PREVIOUS_REPORT, build, judge, load_cases, snapshot
from fqcheck import cli

CASES = load_cases()
SUBPROCESS_CASES = ("yaml_python_tag_never_executed", "nan_in_channel", "out_under_a_regular_file",
                    "env_source_date_epoch_word", "yaml_recursive_alias",
                    "out_filesystem_root")
DEFAULT_ARGS = ["run", "{spec}", "--out", "{out}"]
# run-only: the problem is in run's options or its output directory, not in the spec
VALIDATE_CASES = [c for c in CASES
                  if c.get("args", DEFAULT_ARGS) == DEFAULT_ARGS and not c.get("run_only")]


def test_corpus_size() -> None:
    assert len(CASES) >= 180
    kinds = {c["id"].split("_")[0] for c in CASES}
    assert {"yaml", "spec", "data", "fit", "inline", "out", "env", "limit", "number",
            "message"} <= kinds


def _run(case: dict, built, capsys: pytest.CaptureFixture[str],  # type: ignore[no-untyped-def]
         monkeypatch: pytest.MonkeyPatch, argv: list[str]) -> None:
    if built.needs_non_root and os.geteuid() == 0:
        pytest.skip("chmod 000 does not stop root from reading; the directory-in-place-of-a-"
                    "file case covers an unopenable data file")
    monkeypatch.chdir(built.cwd)  # a default reports/<stem>/ would land here, and be seen
    for k, v in built.env.items():
        monkeypatch.setenv(k, v)
    before = snapshot(built.root)
    root_before = sorted(os.listdir("/"))
    rc = cli.main(argv)
    captured = capsys.readouterr()
    judge(case, built, rc, captured.out, captured.err)
    after = snapshot(built.root)
    assert sorted(after) == sorted(before), "the run added or removed files"
    changed = [p for p in before if before[p] != after[p]]
    assert not changed, f"the run changed {changed}"
    assert sorted(os.listdir("/")) == root_before, "the run left something in /"
    for name, data in PREVIOUS_REPORT.items():
        assert (built.out / name).read_bytes() == data


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_bad_input(case: dict, tmp_path: Path, capsys: pytest.CaptureFixture[str],
                   monkeypatch: pytest.MonkeyPatch) -> None:
    built = build(case, tmp_path)
    _run(case, built, capsys, monkeypatch, built.argv)


@pytest.mark.parametrize("case", VALIDATE_CASES, ids=[c["id"] for c in VALIDATE_CASES])
def test_validate_refuses_what_run_refuses(case: dict, tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str],
                                           monkeypatch: pytest.MonkeyPatch) -> None:
    built = build(case, tmp_path)
    _run(case, built, capsys, monkeypatch, ["validate", "--full", str(built.spec)])


@pytest.mark.parametrize("case_id", SUBPROCESS_CASES)
def test_bad_input_subprocess(case_id: str, tmp_path: Path) -> None:
    """The installed entry point, in a fresh interpreter: the same one line, no traceback."""
    case = next(c for c in CASES if c["id"] == case_id)
    built = build(case, tmp_path)
    before = snapshot(tmp_path)
    env = {k: v for k, v in os.environ.items() if k != "FQCHECK_DEBUG"} | built.env
    fqcheck = Path(sys.executable).with_name("fqcheck")
    cmd = [str(fqcheck)] if fqcheck.exists() else [sys.executable, "-m", "fqcheck.cli"]
    proc = subprocess.run([*cmd, *built.argv], cwd=built.cwd,
                          capture_output=True, text=True, timeout=120, env=env)
    judge(case, built, proc.returncode, proc.stdout, proc.stderr)
    assert snapshot(tmp_path) == before
    assert not (tmp_path / "PWNED").exists() and not (built.campaign / "PWNED").exists()


# Spec-level problems a check's criterion would meet: plain `validate` (no data read)
# refuses them as `run` does, with the same line.
STATIC_CASES = [c for c in VALIDATE_CASES if c["id"] in (
    "unknown_boundary_set", "inline_boundary_not_a_number", "inline_boundary_bad_confidence",
    "inline_boundary_malformed_polygon", "unknown_criterion_option",
    "criterion_option_wrong_type")]


@pytest.mark.parametrize("case", STATIC_CASES, ids=[c["id"] for c in STATIC_CASES])
def test_plain_validate_refuses_bad_criterion_setups(case: dict, tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str],
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    built = build(case, tmp_path)
    _run(case, built, capsys, monkeypatch, ["validate", str(built.spec)])


def test_the_static_cases_exist() -> None:
    assert len(STATIC_CASES) == 6
