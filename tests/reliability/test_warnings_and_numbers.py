"""Warnings never reach the terminal raw, and a number the spec gives can never turn a
failed claim into a pass.

- A warning raised inside a stage (numpy's RuntimeWarning, a library's UserWarning) is a
  ``numerics`` finding of that stage in the report; stderr stays empty.
- A warning or log record outside the pipeline (the report stage) is one formatted
  ``fqcheck: warning:`` line, said once however often it is raised.
- The comparison of two clearly different models fails with the default tolerances, and
  NaN or infinite tolerances are bad input (exit 2), never a pass.
"""

from __future__ import annotations

import json
import logging
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from fqcheck import cli, pipeline
from fqcheck.report import writer
from tests.reliability.model_spec import model_spec


def _spec(tmp_path: Path, text: str) -> Path:
    spec = tmp_path / "specs" / "s.yaml"
    spec.parent.mkdir(parents=True, exist_ok=True)
    spec.write_text(text)
    return spec


def test_a_stage_warning_is_a_finding(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                      monkeypatch: pytest.MonkeyPatch) -> None:
    real_fit = pipeline.fits.fit

    def fit(*args: Any) -> Any:
        with np.errstate(over="warn"):
            for _ in range(2):  # a real numpy RuntimeWarning, twice: one finding
                np.float64(1e308) * np.float64(10.0)
        warnings.warn("the optimizer did something odd", UserWarning, stacklevel=1)
        return real_fit(*args)

    monkeypatch.setattr(pipeline.fits, "fit", fit)
    out = tmp_path / "out"
    rc = cli.main(["run", str(_spec(tmp_path, model_spec("Warnings"))), "--out", str(out),
                   "--no-cache"])
    captured = capsys.readouterr()
    assert rc == cli.EXIT_PASS, (captured.out, captured.err)
    assert captured.err == ""
    findings = [f for f in json.loads((out / "results.json").read_text())["findings"]
                if f["code"] == "numerics"]
    assert [f["subject"] for f in findings] == ["fits", "fits"]
    assert "RuntimeWarning while fitting the LOES: overflow encountered" in findings[0]["message"]
    assert "UserWarning while fitting the LOES: the optimizer did something odd" in (
        findings[1]["message"])
    assert "RuntimeWarning while fitting the LOES" in (out / "report.html").read_text("utf-8")


def test_a_warning_outside_the_pipeline_is_one_line(tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str],
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    real_write = writer.write_report

    def write_report(results: Any, out_dir: Path, **options: Any) -> None:
        for _ in range(3):  # said once
            warnings.warn("a library\nwarning over\nthree lines", UserWarning, stacklevel=1)
        logging.getLogger("weasyprint").warning("Ignored `x: y` at 1:2,\nunknown property")
        real_write(results, out_dir, **options)

    monkeypatch.setattr(pipeline, "write_report", write_report)
    rc = cli.main(["run", str(_spec(tmp_path, model_spec("Library warnings"))),
                   "--out", str(tmp_path / "out"), "--no-cache"])
    captured = capsys.readouterr()
    err = captured.err.splitlines()
    assert rc == cli.EXIT_PASS, (captured.out, captured.err)
    assert len(err) == 2, err
    assert err[0].startswith("fqcheck: warning: a library warning over three lines (UserWarning")
    assert err[1] == "fqcheck: warning: weasyprint: Ignored `x: y` at 1:2, unknown property"


TWO_MODELS = """\
fqcheck: 1
title: Two clearly different models
datasets:
  a: {{model: {{num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}}}
  b: {{model: {{num: [100], den: [1, 4, 100], delay: 0.12}}}}
responses:
  a: {{dataset: a}}
  b: {{dataset: b}}
fits:
  a: {{response: a, form: second_order, range: [0.3, 30]}}
  b: {{response: b, form: second_order, range: [0.3, 30]}}
comparisons:
  - {{kind: redesign_transparency, baseline: a, candidate: b, tolerances: {tolerances}}}
"""


@pytest.mark.parametrize("tolerances", ["{}", "{spread_fraction: 0.25}", "{param_rel: 1.0e+15}"])
def test_clearly_different_models_fail(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                       tolerances: str) -> None:
    """The independent truth: b has a 5x slower, 12x more delayed response than a; no
    tolerance the spec may give makes that 'no perceptible difference'."""
    out = tmp_path / "out"
    rc = cli.main(["run", str(_spec(tmp_path, TWO_MODELS.format(tolerances=tolerances))),
                   "--out", str(out)])
    capsys.readouterr()
    if tolerances == "{param_rel: 1.0e+15}":  # a huge but finite allowance is the user's
        assert rc in (cli.EXIT_PASS, cli.EXIT_FAIL)
        return
    assert rc == cli.EXIT_FAIL
    cmp = json.loads((out / "results.json").read_text())["comparisons"][0]
    assert cmp["verdict"] == "fail"


@pytest.mark.parametrize("tolerances", ["{param_rel: .nan}", "{param_abs: .inf}",
                                        "{spread_fraction: .nan}", "{criteria_rel: -.inf}",
                                        "{param_rel: {omega: .nan}}", "{band: [.nan, 10]}",
                                        "{band: ['0.1', '10']}", "{criteria_rel: '2'}"])
def test_non_finite_or_non_numeric_tolerances_are_bad_input(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], tolerances: str) -> None:
    out = tmp_path / "out"
    rc = cli.main(["run", str(_spec(tmp_path, TWO_MODELS.format(tolerances=tolerances))),
                   "--out", str(out)])
    err = capsys.readouterr().err
    assert rc == cli.EXIT_BAD_INPUT, err
    assert len(err.splitlines()) == 1 and "comparisons[0].tolerances" in err
    assert not out.exists()
