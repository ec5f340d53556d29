"""A stage's independent items in forked worker processes (identification, fits).

``Workers(task, n_items)`` forks up to the usable CPUs (``FQCHECK_JOBS``; 1 = serial, in
this process; also serial without ``fork``) once the stage's inputs are in memory: the
children hold ``task`` and what it closes over from the fork, so an item sends only its
arguments and only its result comes back (pickled). Each item is the same computation as
in this process, BLAS on one thread in both, so a parallel run gives the serial run's
results bit for bit (tests/pipeline/test_workers.py).

Warnings an item raises come back with its result and are raised again here, with their
origin, so that the stage records them as in a serial run. An item that raises, or whose
worker died, is run again here: its error is then this process's own, with its file,
line and key, and a stage that takes its results in order raises the error a serial run
would. Ctrl-C is this process's to answer: the workers ignore SIGINT and end with this
process (``report.parallel.worker_init``).
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from types import TracebackType
from typing import Any, Generic, TypeVar

from fqcheck.pipeline.cache import StageCache, recorded_warnings
from fqcheck.report.parallel import can_fork, end_pool, fork_pool, processes_wanted

R = TypeVar("R")

#: The running stage's task, set just before the fork and read by the children.
_TASK: Callable[..., Any] | None = None
_CACHE: StageCache | None = None

_Warned = list[tuple[str, type[Warning], str, int]]
_Outcome = tuple[bool, Any, _Warned, int, int]


def _call(*args: Any) -> _Outcome:
    """In a worker: (ok, result, warnings raised, cache hits, cache misses) of the task."""
    assert _TASK is not None
    hits, misses = (_CACHE.hits, _CACHE.misses) if _CACHE is not None else (0, 0)
    with recorded_warnings() as caught:
        try:
            out = _TASK(*args)
        except Exception:  # run again in the parent, which raises it with its context
            return False, None, [], 0, 0
    warned = [(str(w.message), w.category, w.filename, w.lineno) for w in caught]
    if _CACHE is not None:
        hits, misses = _CACHE.hits - hits, _CACHE.misses - misses
    return True, out, warned, hits, misses


def _started() -> int:
    return os.getpid()


class Item(Generic[R]):
    """One submitted item: ``result()`` waits for it (or computes it here when serial)."""

    def __init__(self, owner: Workers[R], args: tuple[Any, ...],
                 future: Future[_Outcome] | None) -> None:
        self._owner, self._args, self._future = owner, args, future

    def result(self) -> R:
        """The task's result for this item; its warnings are raised again here."""
        outcome: _Outcome | None = None
        if self._future is not None:
            try:
                outcome = self._future.result()
            except BrokenProcessPool:  # a worker died: what is left runs here
                self._owner.close()
            except Exception:  # a result that did not pickle, say: computed here
                outcome = None
        if outcome is None or not outcome[0]:
            return self._owner.task(*self._args)
        _, value, warned, hits, misses = outcome
        for message, category, filename, lineno in warned:
            warnings.warn_explicit(message, category, filename, lineno)
        cache = self._owner.cache
        if cache is not None:
            cache.hits += hits
            cache.misses += misses
        return value


class Workers(Generic[R]):
    """Forked processes running ``task`` on the items submitted (context manager)."""

    def __init__(self, task: Callable[..., R], n_items: int,
                 cache: StageCache | None = None, processes: int | None = None) -> None:
        global _TASK, _CACHE
        self.task, self.cache = task, cache
        self._pool: ProcessPoolExecutor | None = None
        n = processes_wanted(n_items) if processes is None else max(1, min(processes, n_items))
        if n < 2 or not can_fork():
            return
        _TASK, _CACHE = task, cache
        try:
            self._pool = fork_pool(n)
            self._pool.submit(_started).result()  # fork now, while _TASK is this task's
        except (BrokenProcessPool, OSError):
            self.close()
        finally:
            _TASK, _CACHE = None, None  # the children hold their own copy

    @property
    def parallel(self) -> bool:
        return self._pool is not None

    def submit(self, *args: Any) -> Item[R]:
        """Start ``task(*args)`` in a worker (serial: when its result is asked for)."""
        future = None
        if self._pool is not None:
            try:
                future = self._pool.submit(_call, *args)
            except (BrokenProcessPool, RuntimeError):
                self.close()
        return Item(self, args, future)

    def close(self) -> None:
        """End the workers; items not yet taken are computed here when asked for."""
        if self._pool is not None:
            pool, self._pool = self._pool, None
            end_pool(pool)

    def __enter__(self) -> Workers[R]:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
