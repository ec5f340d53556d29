"""results.json: strict, deterministic, and equal to the Results it records."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from synthetic import make_results

from fqcheck.report import results_to_json
from fqcheck.report.json_out import SIGNIFICANT_DIGITS, dumps_results, round_sig
from fqcheck.report.results import RESULTS_SCHEMA_VERSION, Results


def _strict_loads(text: str) -> object:
    def refuse(name: str) -> None:
        raise ValueError(f"non-strict JSON constant {name}")

    return json.loads(text, parse_constant=refuse)


def test_round_sig_known_values() -> None:
    assert round_sig(1 / 3) == 0.3333333333
    assert round_sig(2 / 3) == 0.6666666667
    assert round_sig(123456789012.0) == 123456789000.0
    assert round_sig(-1.23456789012e-7) == -1.234567890e-7
    assert round_sig(float("nan")) is None
    assert round_sig(float("inf")) is None
    assert math.copysign(1.0, round_sig(-0.0) or 0.0) == 1.0


def test_bytes_identical_across_runs_and_rebuilds(results: Results) -> None:
    a = dumps_results(results)
    assert a == dumps_results(results)
    assert a == dumps_results(make_results(n_conditions=1))  # same seed, fresh objects
    assert a.endswith("}\n") and not a.endswith("\n\n")
    a.encode("utf-8")


def test_strict_json_without_nan(results: Results) -> None:
    text = dumps_results(results)
    doc = _strict_loads(text)
    assert isinstance(doc, dict)
    for token in ("NaN", "Infinity"):
        assert token not in text


def test_contract_keys(results: Results) -> None:
    doc = results_to_json(results)
    assert doc["schema_version"] == RESULTS_SCHEMA_VERSION
    for key in ("fqcheck_version", "spec", "inputs", "responses", "fits", "checks",
                "comparisons", "findings", "convention", "versions", "verdict"):
        assert key in doc
    assert doc["spec"] == {"path": results.spec_path, "sha256": results.spec_sha256}
    assert [i["sha256"] for i in doc["inputs"]] == [f.sha256 for f in results.inputs]
    assert list(doc["fits"]) == list(results.fits)  # insertion order kept
    assert doc["verdict"] == "fail"  # the fixture has two Level-2 delays: a failed check
    for fr in doc["responses"].values():
        assert set(fr) >= {"omega", "gain_db", "phase_deg", "coherence", "random_error",
                           "input", "output"}
    for fit in doc["fits"].values():
        assert set(fit) >= {"form", "responses", "range", "cost", "rating", "converged",
                            "message", "params", "per_response", "muad", "warnings",
                            "n_starts", "n_best_basin", "ill_posed"}
        for p in fit["params"].values():
            assert set(p) >= {"value", "fixed", "stderr", "at_bound", "min", "max"}


def test_numbers_equal_results_within_rounding(results: Results) -> None:
    doc = _strict_loads(dumps_results(results))
    assert isinstance(doc, dict)
    rtol = 10.0 ** (1 - SIGNIFICANT_DIGITS)
    for rid, fr in results.responses.items():
        out = doc["responses"][rid]
        np.testing.assert_allclose(out["omega"], fr.omega, rtol=rtol)
        np.testing.assert_allclose(out["gain_db"], fr.gain_db, rtol=rtol)
        np.testing.assert_allclose(out["phase_deg"], fr.phase_deg, rtol=rtol, atol=1e-12)
        np.testing.assert_allclose(out["coherence"], fr.coherence, rtol=rtol)
        # the gain of H itself, independent of the FrequencyResponse property
        np.testing.assert_allclose(out["gain_db"], 20 * np.log10(np.abs(fr.H)), rtol=rtol)
    for fid, fit in results.fits.items():
        out = doc["fits"][fid]
        assert out["cost"] == pytest.approx(fit.cost, rel=rtol)
        for name, p in fit.params.items():
            q = out["params"][name]
            assert q["value"] == pytest.approx(p.value, rel=rtol, abs=1e-300)
            assert q["fixed"] is p.fixed and q["at_bound"] is p.at_bound
            assert (q["stderr"] is None) == (not math.isfinite(p.stderr))
            assert (q["max"] is None) == math.isinf(p.max)
        rf = fit.per_response[0]
        np.testing.assert_allclose(out["per_response"][0]["loes_gain_db"], rf.loes_gain_db,
                                   rtol=rtol)
    for v, out in zip(results.checks, doc["checks"], strict=True):
        assert out["id"] == v.id and out["level"] == v.level
        assert out["outcome"] == v.result and out["pass"] is (v.result == "pass")
        assert out["pass_on_estimate"] is v.passed
        assert out[v.subject_kind] == v.subject
        for k, x in v.values.items():
            assert out["values"][k] == pytest.approx(x, rel=rtol)
    for c, out in zip(results.comparisons, doc["comparisons"], strict=True):
        np.testing.assert_allclose(out["ratio"]["gain_db"], c.ratio_gain_db, rtol=rtol)
        assert out["verdict"] == c.verdict


def test_muad_inside_from_the_muad_check(results: Results) -> None:
    doc = results_to_json(results)
    muad_fits = {v.subject: v.passed for v in results.checks if v.criterion == "muad"}
    for fid in results.fits:
        assert doc["fits"][fid]["muad"]["inside"] == muad_fits.get(fid)
    assert any(doc["fits"][f]["muad"]["inside"] is None for f in results.fits)


def test_failed_and_unevaluated_checks(results: Results) -> None:
    doc = results_to_json(results)
    by_crit = {c["criterion"]: c for c in doc["checks"]}
    assert by_crit["equivalent_time_delay"]["pass"] is False
    assert by_crit["equivalent_time_delay"]["level"] == 2
    assert [b["value"] for b in by_crit["equivalent_time_delay"]["boundaries"]] == [0.1, 0.2, 0.25]
    assert by_crit["bandwidth"]["evaluated"] is False and by_crit["bandwidth"]["pass"] is False
    assert "response" in by_crit["bandwidth"] and "fit" not in by_crit["bandwidth"]
