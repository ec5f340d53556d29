"""Failures inside a run are results, not crashes: each appears in results.json with its
reason, the report is written, and the run exits 1."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from fqcheck import cli
from fqcheck.loes import fitting
from tests.reliability.model_spec import model_spec

# lag: q/F = 1/(s + 1), so theta/F = 1/(s (s + 1)) has phase -90 - atan(w) deg: it never
# reaches -180 deg, and the phase bandwidth (phase -135 deg) is exactly w = 1 rad/s.
# sp: a short-period model without V_tas_mps: CAP cannot be formed.
# lo/hi: grids 0.1-1 and 5-50 rad/s: no common band to compare on.
SPEC = """\
fqcheck: 1
title: Failures are results
datasets:
  lag:
    model: {num: [1], den: [1, 1]}
  sp:
    model: {num: [3.0, 2.1], den: [1, 2.8, 4.0], delay: 0.05}
    condition: {config: cruise}
  lo:
    model: {num: [1], den: [1, 2, 1]}
  hi:
    model: {num: [1], den: [1, 2, 1]}
responses:
  lag: {dataset: lag}
  sp: {dataset: sp}
  lo: {dataset: lo, omega: {min: 0.1, max: 1}}
  hi: {dataset: hi, omega: {min: 5, max: 50}}
fits:
  sp: {response: sp, form: pitch_rate_sp, range: [0.3, 10]}
checks:
  - {criterion: bandwidth, response: lag}
  - {criterion: cap, fit: sp}
comparisons:
  - {kind: redesign_transparency, baseline: lo, candidate: hi}
"""

SMOKE = model_spec("Optimizer failure")


def _run(tmp_path: Path, text: str, capsys: pytest.CaptureFixture[str]) -> tuple[int, dict]:
    spec = tmp_path / "specs" / "s.yaml"
    spec.parent.mkdir(parents=True)
    spec.write_text(text)
    out = tmp_path / "out"
    # no stage cache: a fit made with a broken optimizer (below) must not be stored, or a
    # later run of the same campaign in this session reads it (it did: exit 1, not 0)
    rc = cli.main(["run", str(spec), "--out", str(out), "--no-cache"])
    err = capsys.readouterr().err
    assert "Traceback" not in err and "internal error" not in err, err
    for name in ("report.pdf", "report.html", "results.json"):
        assert (out / name).stat().st_size > 0, name
    return rc, json.loads((out / "results.json").read_text())


def test_unevaluable_criteria_and_comparison_are_results(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rc, res = _run(tmp_path, SPEC, capsys)
    assert rc == cli.EXIT_FAIL  # not shown: exit 1, the report written
    assert res["verdict"] == "inconclusive"  # nothing could be shown either way
    checks = {c["id"]: c for c in res["checks"]}
    bw = checks["bandwidth:lag"]
    assert bw["evaluated"] is False and bw["pass"] is False
    assert bw["outcome"] == "inconclusive" and bw["why"].startswith("not evaluated")
    assert "-180" in bw["reason"]
    assert bw["values"]["omega_bw_phase"] == pytest.approx(1.0, rel=1e-3)
    cap = checks["cap:sp"]
    assert cap["evaluated"] is False and cap["pass"] is False
    assert cap["outcome"] == "inconclusive"
    assert "V_tas_mps" in cap["reason"]
    (cmp,) = res["comparisons"]
    assert cmp["verdict"] == "inconclusive"
    assert any("no coherent data" in r.lower() for r in cmp["reasons"])


def test_optimizer_failure_is_a_result(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                       monkeypatch: pytest.MonkeyPatch) -> None:
    """least_squares raising (a singular Jacobian, say) makes an unconverged fit, not a crash."""
    calls = []

    def broken(*args: object, **kwargs: object) -> None:
        calls.append(1)
        raise np.linalg.LinAlgError("SVD did not converge")

    monkeypatch.setattr(fitting, "least_squares", broken)
    monkeypatch.setenv("FQCHECK_CACHE_DIR", str(tmp_path / "cache"))  # the optimizer must run
    rc, res = _run(tmp_path, SMOKE, capsys)
    assert calls, "the optimizer was never called"
    assert rc == cli.EXIT_FAIL
    fit = res["fits"]["col"]
    assert fit["converged"] is False
    assert "SVD did not converge" in fit["message"]
    for c in res["checks"]:
        assert c["evaluated"] is False and c["pass"] is False
        assert c["outcome"] == "inconclusive"
        assert "did not converge" in c["reason"]
    assert res["verdict"] == "inconclusive"
