"""A run killed (SIGKILL) at any point leaves the previous report complete, byte for byte;
what a killed run leaves behind is hidden and removed by the next successful run."""

from __future__ import annotations

import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fqcheck import cli
from tests.reliability.model_spec import model_spec

KILLABLE = Path(__file__).with_name("killable_run.py")
SPEC = model_spec("Killed-run test")
NAMES = ("report.pdf", "report.html", "results.json")


def _files(out: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(out.iterdir())}


def _complete(files: dict[str, bytes]) -> bool:
    """All three files, a PDF that ends, results.json that parses with a verdict."""
    if sorted(files) != sorted(NAMES):
        return False
    pdf = files["report.pdf"]
    if not (pdf.startswith(b"%PDF") and pdf.rstrip().endswith(b"%%EOF")):
        return False
    return json.loads(files["results.json"])["verdict"] == "pass"


def _start(point: str, spec: Path, out: Path) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, str(KILLABLE), point, "run", str(spec),
                             "--out", str(out)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=spec.parent)


def _kill_at(point: str, spec: Path, out: Path) -> None:
    _kill(point, _start(point, spec, out))


def _kill(point: str, proc: subprocess.Popen[str]) -> None:
    assert proc.stdout is not None
    line = proc.stdout.readline()  # blocks until the pause (or the end of the process)
    assert line.strip() == f"PAUSED {point}", (line, proc.stderr.read() if proc.stderr else "")
    proc.send_signal(signal.SIGKILL)
    assert proc.wait(timeout=30) == -signal.SIGKILL


def _hidden_leftovers(parent: Path) -> list[str]:
    return sorted(p.name for p in parent.iterdir() if p.name.startswith(".out."))


def _visible(parent: Path) -> list[str]:
    return sorted(p.name for p in parent.iterdir() if not p.name.startswith("."))


@pytest.fixture(scope="module")
def first_report(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """The previous report: one real run, copied into each test's directory."""
    root = tmp_path_factory.mktemp("first")
    spec = root / "specs" / "k.yaml"
    spec.parent.mkdir()
    spec.write_text(SPEC)
    out = root / "out"
    assert cli.main(["run", str(spec), "--out", str(out)]) == cli.EXIT_PASS
    assert _complete(_files(out))
    return spec, out


@pytest.fixture()
def campaign(first_report: tuple[Path, Path], tmp_path: Path) -> tuple[Path, Path]:
    spec = tmp_path / "specs" / "k.yaml"
    spec.parent.mkdir()
    spec.write_text(SPEC)
    shutil.copytree(first_report[1], tmp_path / "out")
    return spec, tmp_path / "out"


def test_killed_at_each_stage_of_writing(campaign: tuple[Path, Path],
                                         capsys: pytest.CaptureFixture[str]) -> None:
    """Killed while writing the PDF or just before the swap: the previous report, byte for
    byte.  Killed just after the swap: the new report, complete.  Either way only hidden
    directories are left, and the next successful run removes them."""
    spec, out = campaign
    previous = _files(out)
    procs = [(point, _start(point, spec, out)) for point in ("mid_write", "before_swap")]
    for point, proc in procs:  # both run at once: neither touches out/ before its pause
        _kill(point, proc)
        assert _files(out) == previous, point
        assert _visible(out.parent) == ["out", "specs"], point
    assert len(_hidden_leftovers(out.parent)) == 2  # one unfinished report per killed run
    before_swap = set(_hidden_leftovers(out.parent))

    _kill_at("after_swap", spec, out)
    assert _complete(_files(out))
    assert _visible(out.parent) == ["out", "specs"]
    (old,) = set(_hidden_leftovers(out.parent)) - before_swap
    assert _files(out.parent / old) == previous  # the swap happened; the old one is hidden

    assert cli.main(["run", str(spec), "--out", str(out)]) == cli.EXIT_PASS
    capsys.readouterr()
    assert _complete(_files(out))
    assert _hidden_leftovers(out.parent) == []


def test_killed_after_random_delays(campaign: tuple[Path, Path]) -> None:
    """Wherever the kill lands (import, identification, fit, PDF, swap), the directory holds
    a complete report: the previous one byte for byte, or (killed after the swap) the new."""
    spec, out = campaign
    previous = _files(out)
    rng = random.Random(int(os.environ.get("FQCHECK_KILL_SEED", "8")))
    for _ in range(2):
        proc = _start("none", spec, out)
        time.sleep(rng.uniform(0.2, 4.0))
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
        now = _files(out)
        assert now == previous or _complete(now), sorted(now)
        assert _visible(out.parent) == ["out", "specs"]
