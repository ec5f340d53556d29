"""A programme of campaigns: the stage cache never changes a number, survives torn entries
and concurrent runs; many specs run at once locally or on a Dask cluster with the same
results; one bad spec does not stop the others; the index lists every campaign."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import cli, pipeline
from fqcheck.pipeline.cache import StageCache, key
from fqcheck.report.json_out import dumps_results

RATE_HZ = 50.0


@pytest.fixture(autouse=True)
def _reproducible_date(monkeypatch: pytest.MonkeyPatch) -> None:
    """results.json and the report record the run's start; runs compared here byte for byte
    are made at different times, so the date is fixed as a reproducible build fixes it."""
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")


def _record(path: Path, omega: float, zeta: float, seed: int) -> None:
    """An exponential sweep through omega^2 / (s^2 + 2 zeta omega s + omega^2), two sweeps."""
    from scipy import signal

    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 130.0, 1.0 / RATE_HZ)
    tt = np.mod(t, 64.0)
    u = np.sin(0.3 * 64.0 / np.log(40.0) * (np.exp(tt / 64.0 * np.log(40.0)) - 1.0))
    _, y, _ = signal.lsim(([omega**2], [1.0, 2 * zeta * omega, omega**2]), u, t)
    y = y + rng.normal(0.0, 0.002, t.size)
    np.savetxt(path, np.column_stack([t, u, y]), delimiter=",", header="t,u,y", comments="",
               fmt="%.9g")


def _campaign(root: Path, name: str, omega: float, fit_range: list[float]) -> Path:
    (root / "data").mkdir(parents=True, exist_ok=True)
    (root / "specs").mkdir(parents=True, exist_ok=True)
    _record(root / "data" / f"{name}.csv", omega, 0.4, seed=len(name))
    doc = {"fqcheck": 1, "title": f"campaign {name}",
           "datasets": {"d": {"file": f"../data/{name}.csv", "time": "t",
                              "channels": {"u": {"column": "u"}, "y": {"column": "y"}}}},
           "responses": {"r": {"dataset": "d", "input": "u", "output": "y",
                               "omega": {"min": 0.2, "max": 20}}},
           "fits": {"f": {"response": "r", "form": "second_order", "range": fit_range}},
           "checks": [{"criterion": "equivalent_time_delay", "fit": "f"}]}
    path = root / "specs" / f"{name}.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_the_cache_changes_no_number(tmp_path: Path) -> None:
    spec = pipeline.load(_campaign(tmp_path, "a", 6.0, [0.5, 15]))
    plain = dumps_results(pipeline.run(spec))
    cold = StageCache(tmp_path / "cache")
    assert dumps_results(pipeline.run(spec, cold)) == plain
    assert cold.misses == 2 and cold.hits == 0  # the response and the fit
    warm = StageCache(tmp_path / "cache")
    assert dumps_results(pipeline.run(spec, warm)) == plain
    assert warm.hits == 2 and warm.misses == 0


def test_a_torn_or_corrupt_entry_is_a_miss(tmp_path: Path) -> None:
    spec = pipeline.load(_campaign(tmp_path, "a", 6.0, [0.5, 15]))
    cache = StageCache(tmp_path / "cache")
    plain = dumps_results(pipeline.run(spec, cache))
    entries = sorted((tmp_path / "cache").rglob("*.pkl"))
    assert len(entries) == 2
    entries[0].write_bytes(entries[0].read_bytes()[:-100])  # a killed writer's half
    entries[1].write_bytes(b"not a cache entry")
    again = StageCache(tmp_path / "cache")
    assert dumps_results(pipeline.run(spec, again)) == plain
    assert again.misses == 2 and again.hits == 0
    assert StageCache(tmp_path / "cache").get(key("fit", {"x": 1})) is None


def test_editing_a_fit_range_recomputes_that_fit_only(tmp_path: Path) -> None:
    path = _campaign(tmp_path, "a", 6.0, [0.5, 15])
    doc = yaml.safe_load(path.read_text())
    doc["fits"]["g"] = {"response": "r2", "form": "second_order", "range": [0.5, 15]}
    doc["responses"]["r2"] = dict(doc["responses"]["r"])
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    cache_dir = tmp_path / "cache"
    pipeline.run(pipeline.load(path), StageCache(cache_dir))
    doc["fits"]["g"]["range"] = [0.6, 12]
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    warm = StageCache(cache_dir)
    pipeline.run(pipeline.load(path), warm)
    # fit f and response r are read; fit g and its response r2 (whose grid holds g's cost
    # points) are computed again
    assert (warm.hits, warm.misses) == (2, 2)


def test_concurrent_runs_share_the_cache_safely(tmp_path: Path) -> None:
    """Four runs of one campaign at once on one cache directory: every one writes the
    results an uncached run gives."""
    spec = _campaign(tmp_path, "a", 6.0, [0.5, 15])
    runs = [subprocess.Popen([sys.executable, "-m", "fqcheck.cli", "run", str(spec), "--out",
                              str(tmp_path / f"out{i}"), "--cache", str(tmp_path / "cache")],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            for i in range(4)]
    for r in runs:
        _, err = r.communicate(timeout=300)
        assert r.returncode == 0, err.decode()
    texts = {(tmp_path / f"out{i}" / "results.json").read_text() for i in range(4)}
    assert texts == {dumps_results(pipeline.run(pipeline.load(spec)))}


def _programme(tmp_path: Path) -> list[Path]:
    specs = [_campaign(tmp_path, "a", 6.0, [0.5, 15]), _campaign(tmp_path, "b", 9.0, [0.5, 15])]
    bad = tmp_path / "specs" / "c.yaml"
    bad.write_text("fqcheck: 1\ntitle: a missing record\ndatasets:\n"
                   "  d: {file: ../data/none.csv, time: t, channels: {u: {column: u}}}\n")
    return [*specs, bad]


def test_a_programme_runs_every_spec_and_indexes_them(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    specs = _programme(tmp_path)
    out = tmp_path / "reports"
    args = ["run", *map(str, specs), "--out", str(out), "--jobs", "2",
            "--cache", str(tmp_path / "cache")]
    assert cli.main(args) == 2  # the worst of pass, pass and bad input
    index = json.loads((out / "index.json").read_text())
    by_spec = {Path(c["spec"]).stem: c for c in index["campaigns"]}
    assert [by_spec[k]["verdict"] for k in "abc"] == ["pass", "pass", None]
    assert "none.csv" in by_spec["c"]["error"] and by_spec["c"]["exit_code"] == 2
    assert (out / "a" / "report.pdf").is_file() and (out / "b" / "results.json").is_file()
    html = (out / "index.html").read_text()
    assert 'href="a/report.pdf"' in html and "BAD INPUT" in html
    err = capsys.readouterr().err
    assert "c.yaml" in err and "BAD INPUT" in err
    # a second run: the good campaigns are up to date and not run again
    capsys.readouterr()
    assert cli.main(args) == 2
    again = json.loads((out / "index.json").read_text())
    assert [c["up_to_date"] for c in again["campaigns"][:2]] == [True, True]
    assert "(up to date)" in capsys.readouterr().out


def test_a_directory_of_specs_is_a_programme(tmp_path: Path) -> None:
    specs = _programme(tmp_path)
    specs[2].unlink()
    out = tmp_path / "reports"
    assert cli.main(["run", str(specs[0].parent), "--out", str(out), "--no-cache",
                     "--jobs", "1"]) == 0
    assert {c["spec"] for c in json.loads((out / "index.json").read_text())["campaigns"]} == {
        str(specs[0]), str(specs[1])}


def test_dask_cluster_gives_the_local_pool_s_results(tmp_path: Path) -> None:
    distributed = pytest.importorskip("distributed")
    specs = _programme(tmp_path)[:2]
    local, remote = tmp_path / "local", tmp_path / "dask"
    assert cli.main(["run", *map(str, specs), "--out", str(local), "--jobs", "2",
                     "--no-cache"]) == 0
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1",
                                  processes=True, dashboard_address=None) as cluster:
        assert cli.main(["run", *map(str, specs), "--out", str(remote), "--no-cache",
                         "--scheduler", cluster.scheduler_address]) == 0
    for name in ("a", "b"):
        assert (local / name / "results.json").read_text() == (
            remote / name / "results.json").read_text()


def test_an_unreachable_scheduler_is_bad_input(tmp_path: Path) -> None:
    specs = _programme(tmp_path)[:1]
    r = subprocess.run([sys.executable, "-m", "fqcheck.cli", "run", str(specs[0]),
                        "--scheduler", "tcp://127.0.0.1:9", "--out", str(tmp_path / "o")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert "--scheduler" in r.stderr and "Traceback" not in r.stderr


def test_a_fit_that_did_not_converge_is_not_kept(tmp_path: Path,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """A failed fit is computed again next time: the cache keeps converged fits only."""
    from fqcheck.loes import fitting

    spec = pipeline.load(_campaign(tmp_path, "a", 6.0, [0.5, 15]))

    def broken(*args: object, **kwargs: object) -> None:
        raise np.linalg.LinAlgError("SVD did not converge")

    with monkeypatch.context() as m:
        m.setattr(fitting, "least_squares", broken)
        first = StageCache(tmp_path / "cache")
        assert not pipeline.run(spec, first).fits["f"].converged
    again = StageCache(tmp_path / "cache")
    assert pipeline.run(spec, again).fits["f"].converged
    assert (again.hits, again.misses) == (1, 1)  # the response read, the fit computed
