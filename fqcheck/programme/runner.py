"""Run many campaigns: in this process, on a local process pool, or on a Dask cluster.

``run_programme(specs, ...)`` runs each spec into its own report directory and returns
one :class:`CampaignOutcome` each, in the order given; the programme index
(``index.html``, ``index.json``) goes into the parent of the report directories. A bad
spec is an outcome with exit code 2 and its one-line message; the others still run. The
programme's exit code is the worst of its campaigns'.

A campaign whose spec, data files, options and fqcheck version are those of the report
already in its directory (``.fqcheck-run.json``) is not run again ("up to date"); one that
changed runs with the stage cache, so only the responses and fits whose inputs changed
are computed. Workers are separate processes (``concurrent.futures``, or Dask's
``distributed`` with ``scheduler``): each campaign draws its figures serially there, the
parallelism is across campaigns.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from fqcheck.errors import FqcheckError

RUN_KEY_FILE = ".fqcheck-run.json"
EXIT_PASS, EXIT_FAIL, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3


@dataclass(frozen=True)
class CampaignOutcome:
    """What one campaign of a programme gave."""

    spec: str
    out: str
    exit_code: int
    verdict: str | None = None  # pass / fail / inconclusive; None for bad input or a bug
    title: str = ""
    items: tuple[dict[str, str], ...] = ()  # required items not passing: id, outcome, why
    counts: dict[str, int] = field(default_factory=dict)
    error: str = ""
    up_to_date: bool = False
    seconds: float = 0.0
    cache_hits: int = 0
    cache_misses: int = 0

    def as_dict(self) -> dict[str, object]:
        d = asdict(self)
        d["items"] = list(self.items)
        return d


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def run_key(spec_path: Path) -> dict[str, object]:
    """Everything a campaign's report depends on: fqcheck's version, the spec's bytes and
    those of every data file it reads (a bad spec raises its FqcheckError here)."""
    from fqcheck import pipeline
    from fqcheck.pipeline.cache import code_version
    from fqcheck.spec.schema import FileDataset

    spec = pipeline.load(spec_path)
    files = {ds_id: _sha256(spec.data_path(ds_id)) for ds_id, ds in spec.datasets.items()
             if isinstance(ds, FileDataset)}
    return {"fqcheck": code_version(), "spec": spec.sha256, "data": files,
            "epoch": os.environ.get("SOURCE_DATE_EPOCH", "")}


def _summary(results_json: dict[str, Any], spec: Path, out: Path, seconds: float,
             up_to_date: bool, hits: int = 0, misses: int = 0) -> CampaignOutcome:
    """A campaign's outcome from its results.json: the verdict, and each required item
    that did not pass with one sentence why."""
    verdict = str(results_json.get("verdict"))
    checks = {c["id"]: c for c in results_json.get("checks", [])}
    comparisons = {c["id"]: c for c in results_json.get("comparisons", [])}
    claim = list(results_json.get("claim", []))
    items = []
    for entry in claim:
        if entry["outcome"] == "pass":
            continue
        item = checks.get(entry["id"]) or comparisons.get(entry["id"]) or {}
        why = item.get("why") or " ".join(item.get("reasons", [])[:1])
        items.append({"id": entry["id"], "outcome": entry["outcome"], "why": str(why)})
    counts = {k: sum(e["outcome"] == k for e in claim) for k in ("pass", "fail", "inconclusive")}
    return CampaignOutcome(str(spec), str(out), EXIT_PASS if verdict == "pass" else EXIT_FAIL,
                           verdict, str(results_json.get("title", "")), tuple(items), counts,
                           up_to_date=up_to_date, seconds=seconds, cache_hits=hits,
                           cache_misses=misses)


def run_campaign(spec: str, out: str, cache_dir: str | None) -> CampaignOutcome:
    """One campaign into ``out`` (a worker's task: plain arguments, a plain result)."""
    from fqcheck import pipeline

    t0 = time.perf_counter()
    spec_path, out_dir = Path(spec), Path(out)
    try:
        key = run_key(spec_path)
        stamp = out_dir / RUN_KEY_FILE
        if stamp.is_file() and (out_dir / "results.json").is_file():
            try:
                same = json.loads(stamp.read_text()) == key
                previous = json.loads((out_dir / "results.json").read_text()) if same else None
            except (OSError, ValueError):
                previous = None
            if previous is not None:
                return _summary(previous, spec_path, out_dir, time.perf_counter() - t0, True)
        cache = pipeline.StageCache(Path(cache_dir) if cache_dir else None)
        results = pipeline.run_to(spec_path, out_dir, cache, run_key=key)
        from fqcheck.report.json_out import results_to_json

        doc = results_to_json(results)
        return _summary(doc, spec_path, out_dir, time.perf_counter() - t0, False,
                        cache.hits, cache.misses)
    except FqcheckError as err:
        return CampaignOutcome(spec, out, EXIT_BAD_INPUT, error=str(err),
                               seconds=time.perf_counter() - t0)
    except Exception as exc:  # a bug in fqcheck: this campaign's, not the programme's
        return CampaignOutcome(spec, out, EXIT_INTERNAL,
                               error=f"internal error: {type(exc).__name__}: {exc}",
                               seconds=time.perf_counter() - t0)


def _worker_init() -> None:
    os.environ["FQCHECK_JOBS"] = "1"  # parallel across campaigns, not inside one


def _serial_task(task: tuple[str, str, str | None]) -> CampaignOutcome:
    return run_campaign(*task)


def run_programme(tasks: Sequence[tuple[str, str]], *, jobs: int = 1,
                  cache_dir: Path | None = None, scheduler: str | None = None
                  ) -> list[CampaignOutcome]:
    """Run ``(spec, out_dir)`` tasks; in order of ``tasks``."""
    work = [(spec, out, None if cache_dir is None else str(cache_dir)) for spec, out in tasks]
    if scheduler:
        return _on_dask(work, scheduler)
    if jobs <= 1 or len(work) <= 1:
        previous = os.environ.get("FQCHECK_JOBS")
        os.environ["FQCHECK_JOBS"] = "1"  # one campaign at a time, each on one core
        try:
            return [_serial_task(t) for t in work]
        finally:
            if previous is None:
                del os.environ["FQCHECK_JOBS"]
            else:
                os.environ["FQCHECK_JOBS"] = previous
    with ProcessPoolExecutor(max_workers=min(jobs, len(work)),
                             initializer=_worker_init) as pool:
        return list(pool.map(_serial_task, work))


def _on_dask(work: list[tuple[str, str, str | None]], scheduler: str) -> list[CampaignOutcome]:
    """The tasks on the Dask cluster at ``scheduler`` (``pip install 'fqcheck[dask]'``)."""
    try:
        from distributed import Client
    except ImportError:
        raise FqcheckError("--scheduler needs the optional package dask.distributed, which is "
                           "not installed", key="--scheduler",
                           hint="pip install 'fqcheck[dask]'") from None
    try:
        client = Client(scheduler, timeout=10, set_as_default=False)
    except (OSError, TimeoutError) as exc:
        raise FqcheckError(f"cannot reach the Dask scheduler at {scheduler!r} ({exc})",
                           key="--scheduler") from None
    try:
        futures = client.map(_dask_task, work, pure=False)
        return list(client.gather(futures))
    finally:
        client.close()


def _dask_task(task: tuple[str, str, str | None]) -> CampaignOutcome:
    os.environ["FQCHECK_JOBS"] = "1"
    return run_campaign(*task)


def programme_exit_code(outcomes: Sequence[CampaignOutcome]) -> int:
    """The worst of the campaigns' exit codes (0 for none)."""
    return max((o.exit_code for o in outcomes), default=EXIT_PASS)
