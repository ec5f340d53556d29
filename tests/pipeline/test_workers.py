"""Stages in worker processes: the serial run's results bit for bit, its warnings, its errors."""

from __future__ import annotations

import json
import os
import signal
import warnings
from pathlib import Path

import pytest

from fqcheck import pipeline
from fqcheck.errors import FitError
from fqcheck.pipeline.cache import StageCache
from fqcheck.pipeline.workers import Workers
from fqcheck.report.json_out import dumps_results

ROOT = Path(__file__).resolve().parents[2]
needs_fork = pytest.mark.skipif(not hasattr(os, "fork"), reason="workers need fork")


def _square(x: int) -> int:
    if x == 3:
        warnings.warn(f"three is {x}", RuntimeWarning, stacklevel=1)
    if x == 4:
        raise FitError("four is refused", key="x")
    return x * x


@needs_fork
def test_results_in_order_warnings_raised_again_errors_raised_here() -> None:
    with Workers(_square, 6, processes=2) as pool:
        assert pool.parallel
        items = [pool.submit(x) for x in range(6)]
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            got = [items[i].result() for i in (0, 1, 2, 3, 5)]
        assert got == [0, 1, 4, 9, 25]
        assert [str(w.message) for w in caught] == ["three is 3"]
        assert caught[0].category is RuntimeWarning and caught[0].filename == __file__
        with pytest.raises(FitError, match="four is refused"):
            items[4].result()


def _pid(_: int) -> int:
    return os.getpid()


_TEST_PROCESS = os.getpid()


def _die(x: int) -> int:
    if x == 0 and os.getpid() != _TEST_PROCESS:  # a worker dies; this process does not
        os.kill(os.getpid(), signal.SIGKILL)
    return x + 1


@needs_fork
def test_the_work_runs_in_other_processes_and_a_dead_worker_is_replaced_here() -> None:
    with Workers(_pid, 4, processes=2) as pool:
        pids = {pool.submit(i).result() for i in range(4)}
    assert os.getpid() not in pids
    with Workers(_die, 3, processes=2) as pool:
        items = [pool.submit(i) for i in range(3)]
        # the task that killed its worker is computed here, and so is all that was left
        assert [it.result() for it in items] == [1, 2, 3]
        assert not pool.parallel


def test_one_job_is_serial_in_this_process(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("FQCHECK_JOBS", "1")
    with Workers(_pid, 4) as pool:
        assert not pool.parallel
        assert pool.submit(0).result() == os.getpid()


@needs_fork
def test_cache_counts_of_the_workers_reach_this_process(tmp_path: Path) -> None:
    cache = StageCache(tmp_path / "cache")

    def cached(x: int) -> int:
        return cache.get_or_compute("square", {"x": x}, lambda: x * x)

    for expect_hits in (0, 3):
        with Workers(cached, 3, cache, processes=2) as pool:
            assert [pool.submit(x).result() for x in range(3)] == [0, 1, 4]
        assert cache.hits == expect_hits
    assert cache.misses == 3


def _numbers(monkeypatch: pytest.MonkeyPatch, jobs: str) -> dict:
    monkeypatch.setenv("FQCHECK_JOBS", jobs)
    results = pipeline.run(pipeline.load(ROOT / "specs" / "md11_bare_airframe.yaml"))
    doc = json.loads(dumps_results(results))
    doc.pop("run")
    return doc


@needs_fork
def test_a_parallel_campaign_is_the_serial_one_bit_for_bit(monkeypatch: pytest.MonkeyPatch
                                                           ) -> None:
    """md11_bare_airframe: measured responses, phugoid references, a simultaneous fit."""
    assert _numbers(monkeypatch, "2") == _numbers(monkeypatch, "1")


def _in_a_daemon(queue: object) -> None:
    with Workers(_pid, 4, processes=2) as pool:
        queue.put((pool.parallel, [pool.submit(i).result() for i in range(4)]))  # type: ignore[attr-defined]


@needs_fork
def test_a_daemon_process_runs_its_items_itself() -> None:
    """multiprocessing forbids a daemon children: its items run in it, serially."""
    import multiprocessing

    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    p = ctx.Process(target=_in_a_daemon, args=(queue,), daemon=True)
    p.start()
    parallel, pids = queue.get(timeout=60)
    p.join(timeout=60)
    assert not parallel and pids == [p.pid] * 4
