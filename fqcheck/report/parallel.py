"""Draw the report's figures in forked worker processes.

Each job is ``(fig_id, make)``: ``make()`` builds a matplotlib Figure and
``plots.to_svg(fig, fig_id)`` turns it into SVG text. The children are forked
from the report process, so the jobs (closures over the results) reach them
without pickling; only the job index goes out and only the SVG string comes
back. A figure's SVG depends on nothing but its job (fixed hash salt, ids from
``fig_id``), so the parallel render is byte-identical to the serial one.

``render_svgs`` waits for every figure; ``start_svgs`` returns at once and hands out
each figure when it is asked for (``PendingSVGs.get``), so the PDF layout can run in
this process while the figures are drawn in the others.

Faults: the workers ignore SIGINT (Ctrl-C reaches the whole process group; this process
alone answers it, and ends the workers) and end when this process does (killed, it cannot
end them: Linux ``PR_SET_PDEATHSIG``, else a watch on the parent). A worker that dies
(killed, out of memory)
breaks the pool (``concurrent.futures`` notices at once, nothing hangs); every figure it
had not delivered is then drawn here, serially, to the same bytes.

``FQCHECK_JOBS`` sets the number of processes (1 = serial, in this process);
default: the CPUs this process may use. Without ``fork`` (Windows, macOS
spawn) the figures are drawn serially.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from fqcheck.report import environment, plots

#: A figure job: the figure's XML id and the function that draws it.
Job = tuple[str, Callable[[], Any]]

#: An SVG string, or the exception a job raised (the caller decides what it means).
Outcome = str | BaseException

_JOBS: Sequence[Job] = ()  # set in the parent just before the fork, read by the children
_PR_SET_PDEATHSIG = 1  # linux/prctl.h


def _run(index: int) -> Outcome:
    fig_id, make = _JOBS[index]
    try:
        return plots.to_svg(make(), fig_id)
    except Exception as exc:  # returned, not raised: the parent knows the job
        return exc


def _run_pickled(index: int) -> Outcome:
    out = _run(index)
    if isinstance(out, BaseException):
        try:  # an exception that does not pickle must not break the pool
            import pickle

            pickle.dumps(out)
        except Exception:
            return RuntimeError(repr(out))
    return out


def worker_init(parent: int) -> None:
    """In each worker: Ctrl-C is the parent's to answer, and the worker ends with the
    parent (killed, it cannot end its workers; they would wait for work for ever)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)  # Linux: the kernel does it
    except (OSError, AttributeError):
        threading.Thread(target=_watch_parent, args=(parent,), daemon=True).start()
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)


def _watch_parent(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(1.0)
    os._exit(1)


def processes_wanted(n_jobs: int) -> int:
    """Processes for ``n_jobs`` figures: ``FQCHECK_JOBS``, else the usable CPUs."""
    n = environment.jobs()
    if n is None:
        try:
            n = len(os.sched_getaffinity(0))
        except (AttributeError, OSError):
            n = os.cpu_count() or 1
    return max(1, min(n, n_jobs))


def fork_pool(workers: int) -> ProcessPoolExecutor:
    """``workers`` forked processes that ignore Ctrl-C and end with this one
    (``worker_init``); with fork they start at the first submit."""
    return ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork"),
                               initializer=worker_init, initargs=(os.getpid(),))


def end_pool(pool: ProcessPoolExecutor) -> None:
    """Shut ``pool`` down without waiting for its unfinished work: its processes are
    terminated (abandoned work is not waited for) and joined."""
    processes = list(getattr(pool, "_processes", {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for p in processes:
        if p.is_alive():
            p.terminate()
    for p in processes:
        p.join(timeout=5)


def can_fork() -> bool:
    """Whether worker processes can be forked here: ``fork`` exists and this process is
    not a daemon (multiprocessing refuses a daemon children: a pool, a Dask nanny)."""
    return ("fork" in multiprocessing.get_all_start_methods()
            and not multiprocessing.current_process().daemon)


def _serial(jobs: Sequence[Job], index: int) -> Outcome:
    global _JOBS
    _JOBS = jobs
    try:
        return _run(index)
    finally:
        _JOBS = ()


class PendingSVGs:
    """Figures being drawn: ``get(i)`` waits for job ``i`` (drawn here if serial, or if
    the worker drawing it died).

    ``processes`` counts this one, which lays out the PDF meanwhile: the figures get
    ``processes - 1`` workers (default: the usable CPUs, ``FQCHECK_JOBS``). On two cores
    one worker beside the layout beat two (8.2-8.7 s against 8.6-9.1 s for the 717
    report, three renders each), which made three processes share two cores.
    """

    def __init__(self, jobs: Sequence[Job], processes: int | None = None,
                 *, beside: bool = True) -> None:
        global _JOBS
        self._jobs = list(jobs)
        self._done: dict[int, Outcome] = {}
        self._pool: ProcessPoolExecutor | None = None
        self._futures: list[Future[Outcome]] = []
        total = processes_wanted(len(jobs) + 1) if processes is None else max(1, processes)
        workers = min(total - 1 if beside else total, len(jobs))
        if workers >= (1 if beside else 2) and can_fork():
            _JOBS = self._jobs
            try:
                self._pool = fork_pool(workers)
                # submitted in document order: the layout asks for them in that order; with
                # fork every worker starts at the first submit, holding _JOBS
                self._futures = [self._pool.submit(_run_pickled, i)
                                 for i in range(len(self._jobs))]
            except BrokenProcessPool:
                self.close()
            finally:
                _JOBS = ()  # the children hold their own copy from the fork

    def __len__(self) -> int:
        return len(self._jobs)

    def get(self, index: int) -> Outcome:
        """The SVG of job ``index``, or the exception it raised."""
        if index not in self._done:
            out: Outcome | None = None
            if self._pool is not None and index < len(self._futures):
                try:
                    out = self._futures[index].result()
                except BrokenProcessPool:  # a worker died: draw what is missing here
                    self.close()
            self._done[index] = out if out is not None else _serial(self._jobs, index)
        return self._done[index]

    def all(self) -> list[Outcome]:
        """Every outcome in job order (waits for the rest); the processes are ended."""
        out = [self.get(i) for i in range(len(self._jobs))]
        self.close()
        return out

    def close(self) -> None:
        """End the processes (unfinished jobs are abandoned)."""
        if self._pool is not None:
            pool, self._pool = self._pool, None
            for f in self._futures:
                f.cancel()
            self._futures = []
            end_pool(pool)  # abandoned figures: do not wait for them to draw


def render_svgs(jobs: Sequence[Job], processes: int | None = None) -> list[Outcome]:
    """The SVG of every job, in job order; a job that raised gives its exception."""
    n = processes_wanted(len(jobs)) if processes is None else max(1, min(processes, len(jobs)))
    pending = PendingSVGs(jobs, n, beside=False)
    try:
        return pending.all()
    finally:
        pending.close()


def start_svgs(jobs: Sequence[Job], processes: int | None = None) -> PendingSVGs:
    """Start drawing every job; the outcomes are collected with ``PendingSVGs.get``."""
    return PendingSVGs(jobs, processes)
