"""Draw the report's figures in a fork-based process pool.

Each job is ``(fig_id, make)``: ``make()`` builds a matplotlib Figure and
``plots.to_svg(fig, fig_id)`` turns it into SVG text. The children are forked
from the report process, so the jobs (closures over the results) reach them
without pickling; only the job index goes out and only the SVG string comes
back. A figure's SVG depends on nothing but its job (fixed hash salt, ids from
``fig_id``), so the parallel render is byte-identical to the serial one.

``render_svgs`` waits for every figure; ``start_svgs`` returns at once and hands out
each figure when it is asked for (``PendingSVGs.get``), so the PDF layout can run in
this process while the figures are drawn in the others.

``FQCHECK_JOBS`` sets the number of processes (1 = serial, in this process);
default: the CPUs this process may use. Without ``fork`` (Windows, macOS
spawn) the figures are drawn serially.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from multiprocessing.pool import AsyncResult, Pool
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


class PendingSVGs:
    """Figures being drawn: ``get(i)`` waits for job ``i`` (drawn here if serial).

    ``processes`` counts this one, which lays out the PDF meanwhile: the figures get
    ``processes - 1`` workers (default: the usable CPUs, ``FQCHECK_JOBS``). On two cores
    one worker beside the layout beat two (8.2-8.7 s against 8.6-9.1 s for the 717
    report, three renders each), which made three processes share two cores.
    """

    def __init__(self, jobs: Sequence[Job], processes: int | None = None) -> None:
        global _JOBS
        self._jobs = list(jobs)
        self._done: dict[int, Outcome] = {}
        self._pool: Pool | None = None
        self._async: list[AsyncResult[Outcome]] = []
        total = processes_wanted(len(jobs) + 1) if processes is None else max(1, processes)
        workers = min(total - 1, len(jobs))
        if workers >= 1 and "fork" in multiprocessing.get_all_start_methods():
            _JOBS = self._jobs
            try:
                self._pool = multiprocessing.get_context("fork").Pool(workers)
            finally:
                _JOBS = ()  # the children hold their own copy from the fork
            # submitted in document order: the layout asks for them in that order
            self._async = [self._pool.apply_async(_run_pickled, (i,))
                           for i in range(len(self._jobs))]

    def __len__(self) -> int:
        return len(self._jobs)

    def get(self, index: int) -> Outcome:
        """The SVG of job ``index``, or the exception it raised."""
        if index not in self._done:
            if self._pool is None:
                global _JOBS
                _JOBS = self._jobs
                try:
                    self._done[index] = _run(index)
                finally:
                    _JOBS = ()
            else:
                self._done[index] = self._async[index].get()
        return self._done[index]

    def all(self) -> list[Outcome]:
        """Every outcome in job order (waits for the rest); the processes are ended."""
        out = [self.get(i) for i in range(len(self._jobs))]
        self.close()
        return out

    def close(self) -> None:
        """End the processes (unfinished jobs are abandoned)."""
        if self._pool is not None:
            self._pool.terminate()
            self._pool.join()
            self._pool = None
            self._async = []


_TASK: Callable[[int], Any] | None = None  # fork_map's function, inherited by the children


def _run_task(index: int) -> Any:
    assert _TASK is not None
    try:
        return _TASK(index)
    except Exception as exc:  # returned, not raised: the parent decides what it means
        try:
            import pickle

            pickle.dumps(exc)
        except Exception:
            return RuntimeError(repr(exc))
        return exc


def fork_map(fn: Callable[[int], Any], n: int, done: Callable[[int], None] | None = None,
             processes: int | None = None) -> list[Any]:
    """``[fn(0), ..., fn(n - 1)]`` computed in forked processes (``FQCHECK_JOBS``, else the
    usable CPUs; serially here without ``fork`` or with one process); an item that raised
    gives its exception. ``done(k)`` is called here, in order, as item ``k`` arrives. The
    children inherit ``fn`` by the fork; only the index goes out and the result back, so
    the results are those of the serial map."""
    global _TASK
    workers = processes_wanted(n) if processes is None else max(1, min(processes, n))
    out: list[Any] = []
    if workers <= 1 or "fork" not in multiprocessing.get_all_start_methods():
        _TASK = fn
        try:
            for k in range(n):
                out.append(_run_task(k))
                if done is not None:
                    done(k)
        finally:
            _TASK = None
        return out
    _TASK = fn
    try:
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            for k, item in enumerate(pool.imap(_run_task, range(n), chunksize=1)):
                out.append(item)
                if done is not None:
                    done(k)
    finally:
        _TASK = None
    return out


def start_svgs(jobs: Sequence[Job], processes: int | None = None) -> PendingSVGs:
    """Start drawing every job; the outcomes are collected with ``PendingSVGs.get``."""
    return PendingSVGs(jobs, processes)
