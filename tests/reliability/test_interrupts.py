"""Ctrl-C at any stage of a run, through the real CLI in a subprocess: exit 130, one line
on stderr saying what is on disk, never a traceback, the previous report byte for byte
(or, interrupted after the swap, the new one complete). A figure worker that dies is
replaced by drawing its figures in the report process: same bytes, exit 0, nothing said.

Ctrl-C is SIGINT to the whole process group, as a terminal sends it (the figure workers
get it too). ``killable_run.py`` pauses the run at a named point (test code only).
"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.reliability.reports import KILLABLE, is_complete, report_files, visible

NOTHING = "fqcheck: interrupted; nothing written"
INTACT = "fqcheck: interrupted; the previous report is intact"
COMPLETE = "fqcheck: interrupted; the new report is complete"


def _start(point: str, spec: Path, out: Path, jobs: str = "2") -> subprocess.Popen[str]:
    env = {k: v for k, v in os.environ.items() if k != "FQCHECK_DEBUG"}
    env["FQCHECK_JOBS"] = jobs  # one figure worker beside the PDF layout
    # a report is dated by its run's start; runs compared byte for byte fix the date as a
    # reproducible build does
    env.setdefault("SOURCE_DATE_EPOCH", "1700000000")
    return subprocess.Popen([sys.executable, str(KILLABLE), point, "run", str(spec),
                             "--out", str(out), "--no-cache"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=spec.parent, env=env,
                            start_new_session=True)


def _ctrl_c_at(point: str, spec: Path, out: Path) -> tuple[int, str]:
    """Run to ``point``, press Ctrl-C (SIGINT to the process group); (exit code, stderr)."""
    proc = _start(point, spec, out)
    assert proc.stdout is not None and proc.stderr is not None
    line = proc.stdout.readline()
    assert line.strip() == f"PAUSED {point}", (line, proc.stderr.read())
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    return proc.returncode, err


def _one_line(err: str, want: str) -> None:
    assert "Traceback" not in err, err
    assert err.splitlines() == [want], err


@pytest.mark.parametrize("point", ["fit", "figure", "mid_write", "before_swap"])
def test_ctrl_c_keeps_the_previous_report(campaign: tuple[Path, Path], point: str) -> None:
    spec, out = campaign
    previous = report_files(out)
    rc, err = _ctrl_c_at(point, spec, out)
    assert rc == 130
    _one_line(err, INTACT)
    assert report_files(out) == previous
    assert visible(out.parent) == ["out", "specs"]


@pytest.mark.parametrize("point", ["during_swap", "after_swap"])
def test_ctrl_c_at_or_after_the_swap_says_the_new_report_is_complete(
        campaign: tuple[Path, Path], point: str) -> None:
    """During the swap SIGINT is held back until it is done: never half a swap."""
    spec, out = campaign
    previous = report_files(out)
    rc, err = _ctrl_c_at(point, spec, out)
    assert rc == 130
    _one_line(err, COMPLETE)
    assert is_complete(report_files(out)) and report_files(out) != previous


def test_ctrl_c_with_no_previous_report(campaign: tuple[Path, Path]) -> None:
    spec, _ = campaign
    fresh = spec.parent.parent / "fresh"
    rc, err = _ctrl_c_at("fit", spec, fresh)
    assert rc == 130
    _one_line(err, NOTHING)
    assert not fresh.exists()


@pytest.mark.parametrize("point", ["import", "import_error"])
def test_ctrl_c_during_start_up(campaign: tuple[Path, Path], point: str) -> None:
    """SIGINT while the numeric libraries import: as it comes, or turned by a library into
    an ImportError (once an internal error, exit 3)."""
    spec, out = campaign
    previous = report_files(out)
    proc = _start(point, spec, out)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    _one_line(err, INTACT)
    assert report_files(out) == previous


def test_a_killed_figure_worker_is_replaced(campaign: tuple[Path, Path]) -> None:
    """The worker is SIGKILLed at its first figure; the report process draws what it did
    not deliver: the same bytes as an undisturbed run, exit 0, nothing on stderr."""
    spec, out = campaign
    ref = spec.parent.parent / "ref"
    normal = _start("none", spec, ref)
    _, err = normal.communicate(timeout=120)
    assert normal.returncode == 0, err
    proc = _start("kill_worker", spec, out)
    stdout, err = proc.communicate(timeout=120)
    assert "worker killed" in stdout  # the fault did happen
    assert proc.returncode == 0 and err == "", err
    assert report_files(out) == report_files(ref)


def test_ctrl_c_after_random_delays(campaign: tuple[Path, Path]) -> None:
    """Wherever Ctrl-C lands, one line (or the run's own output), no traceback, and a
    complete report: the previous one byte for byte, or the new one."""
    spec, out = campaign
    previous = report_files(out)
    rng = random.Random(int(os.environ.get("FQCHECK_KILL_SEED", "20")))
    for _ in range(3):
        proc = _start("none", spec, out)
        try:
            proc.wait(timeout=rng.uniform(0.05, 5.0))
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGINT)
        _, err = proc.communicate(timeout=60)
        assert "Traceback" not in err, err
        if proc.returncode == 130:
            assert err.splitlines() in ([INTACT], [COMPLETE]), err
        elif proc.returncode == -signal.SIGINT:
            # the interpreter was still starting (no Python handler yet): the default
            # action ended it silently, before any fqcheck code ran
            assert err == "", err
        else:
            assert proc.returncode == 0 and err == "", (proc.returncode, err)
        now = report_files(out)
        assert now == previous or is_complete(now), sorted(now)
        previous = now
        assert visible(out.parent) == ["out", "specs"]


def test_a_killed_run_leaves_no_figure_worker_behind(campaign: tuple[Path, Path]) -> None:
    """SIGKILL of the report process while a worker draws: the worker ends too (before, it
    waited for work for ever, holding the terminal's pipes open)."""
    spec, out = campaign
    previous = report_files(out)
    proc = _start("figure", spec, out)
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "PAUSED figure"  # said by the worker
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=30)  # returns only when every holder of the pipes is gone
    deadline = time.monotonic() + 10.0  # a process may take a moment to finish exiting
    while _living_in_group(proc.pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _living_in_group(proc.pid) == []
    assert report_files(out) == previous


def _living_in_group(pgid: int) -> list[int]:
    """Processes of group ``pgid`` that are not zombies (/proc; a zombie waits for init)."""
    if not Path("/proc/self/stat").exists():
        pytest.skip("needs /proc")
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            out.append(int(stat.parent.name))
    return out
