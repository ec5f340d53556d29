"""Draw the report's figures in a fork-based process pool.

Each job is ``(fig_id, make)``: ``make()`` builds a matplotlib Figure and
``plots.to_svg(fig, fig_id)`` turns it into SVG text. The children are forked
from the report process, so the jobs (closures over the results) reach them
without pickling; only the job index goes out and only the SVG string comes
back. A figure's SVG depends on nothing but its job (fixed hash salt, ids from
``fig_id``), so the parallel render is byte-identical to the serial one.

``FQCHECK_JOBS`` sets the number of processes (1 = serial, in this process);
default: the CPUs this process may use. Without ``fork`` (Windows, macOS
spawn) the figures are drawn serially.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from typing import Any

from fqcheck.errors import ReportError
from fqcheck.report import plots

#: A figure job: the figure's XML id and the function that draws it.
Job = tuple[str, Callable[[], Any]]

#: An SVG string, or the exception a job raised (the caller decides what it means).
Outcome = str | BaseException

_JOBS: Sequence[Job] = ()  # set in the parent just before the fork, read by the children


def _run(index: int) -> Outcome:
    fig_id, make = _JOBS[index]
    try:
        return plots.to_svg(make(), fig_id)
    except Exception as exc:  # returned, not raised: the parent knows the job
        return exc


def _run_pickled(index: int) -> Outcome:
    out = _run(index)
    if isinstance(out, BaseException):
        try:  # an exception that does not pickle must not hang the pool
            import pickle

            pickle.dumps(out)
        except Exception:
            return RuntimeError(repr(out))
    return out


def processes_wanted(n_jobs: int) -> int:
    """Processes for ``n_jobs`` figures: ``FQCHECK_JOBS``, else the usable CPUs."""
    raw = os.environ.get("FQCHECK_JOBS", "").strip()
    if raw:
        try:
            n = int(raw)
        except ValueError as exc:
            raise ReportError(f"FQCHECK_JOBS={raw!r} is not a whole number",
                              key="FQCHECK_JOBS") from exc
        if n < 1:
            raise ReportError(f"FQCHECK_JOBS={raw!r} must be at least 1", key="FQCHECK_JOBS")
    else:
        try:
            n = len(os.sched_getaffinity(0))
        except (AttributeError, OSError):
            n = os.cpu_count() or 1
    return max(1, min(n, n_jobs))


def render_svgs(jobs: Sequence[Job], processes: int | None = None) -> list[Outcome]:
    """The SVG of every job, in job order; a job that raised gives its exception."""
    global _JOBS
    n = processes_wanted(len(jobs)) if processes is None else max(1, min(processes, len(jobs)))
    if n <= 1 or "fork" not in multiprocessing.get_all_start_methods():
        _JOBS = jobs
        try:
            return [_run(i) for i in range(len(jobs))]
        finally:
            _JOBS = ()
    _JOBS = jobs
    try:
        with multiprocessing.get_context("fork").Pool(n) as pool:
            # largest first would balance better, but order of submission does not change
            # the bytes: every result lands at its own index
            return list(pool.map(_run_pickled, range(len(jobs)), chunksize=1))
    finally:
        _JOBS = ()
