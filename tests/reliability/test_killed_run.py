"""A run killed (SIGKILL) at any point leaves the previous report complete, byte for byte;
what a killed run leaves behind is hidden and removed by the next successful run."""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fqcheck import cli
from tests.reliability.reports import KILLABLE, hidden_leftovers, is_complete, report_files, visible


def _start(point: str, spec: Path, out: Path) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, str(KILLABLE), point, "run", str(spec),
                             "--out", str(out), "--no-cache"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=spec.parent)


def _kill_at(point: str, spec: Path, out: Path) -> None:
    _kill(point, _start(point, spec, out))


def _kill(point: str, proc: subprocess.Popen[str]) -> None:
    assert proc.stdout is not None
    line = proc.stdout.readline()  # blocks until the pause (or the end of the process)
    assert line.strip() == f"PAUSED {point}", (line, proc.stderr.read() if proc.stderr else "")
    proc.send_signal(signal.SIGKILL)
    assert proc.wait(timeout=30) == -signal.SIGKILL


def test_killed_at_each_stage_of_writing(campaign: tuple[Path, Path],
                                         capsys: pytest.CaptureFixture[str]) -> None:
    """Killed while writing the PDF or just before the swap: the previous report, byte for
    byte.  Killed just after the swap: the new report, complete.  Either way only hidden
    directories are left, and the next successful run removes them."""
    spec, out = campaign
    previous = report_files(out)
    procs = [(point, _start(point, spec, out)) for point in ("mid_write", "before_swap")]
    for point, proc in procs:  # both run at once: neither touches out/ before its pause
        _kill(point, proc)
        assert report_files(out) == previous, point
        assert visible(out.parent) == ["out", "specs"], point
    assert len(hidden_leftovers(out.parent)) == 2  # one unfinished report per killed run
    before_swap = set(hidden_leftovers(out.parent))

    _kill_at("after_swap", spec, out)
    assert is_complete(report_files(out))
    assert visible(out.parent) == ["out", "specs"]
    (old,) = set(hidden_leftovers(out.parent)) - before_swap
    assert report_files(out.parent / old) == previous  # the swap happened; the old one is hidden

    assert cli.main(["run", str(spec), "--out", str(out)]) == cli.EXIT_PASS
    capsys.readouterr()
    assert is_complete(report_files(out))
    assert hidden_leftovers(out.parent) == []


def test_killed_after_random_delays(campaign: tuple[Path, Path]) -> None:
    """Wherever the kill lands (import, identification, fit, PDF, swap), the directory holds
    a complete report: the previous one byte for byte, or (killed after the swap) the new."""
    spec, out = campaign
    previous = report_files(out)
    rng = random.Random(int(os.environ.get("FQCHECK_KILL_SEED", "8")))
    for _ in range(2):
        proc = _start("none", spec, out)
        time.sleep(rng.uniform(0.2, 4.0))
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
        now = report_files(out)
        assert now == previous or is_complete(now), sorted(now)
        assert visible(out.parent) == ["out", "specs"]
