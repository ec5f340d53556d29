"""fqcheck.run / fqcheck.load: the CLI's path from Python, a spec as a mapping, and the
Jupyter displays."""

from __future__ import annotations

from pathlib import Path

import pytest

import fqcheck
from fqcheck import api, pipeline
from fqcheck.errors import SpecError
from tests.matrix.test_matrix_errors import SPEC, _campaign


def test_run_of_a_path_is_the_pipelines_run(tmp_path: Path) -> None:
    p = _campaign(tmp_path, SPEC)
    a = fqcheck.run(p)
    b = pipeline.run(pipeline.load(p))
    assert a.verdict == b.verdict
    for fid in b.fits:
        assert {n: x.value for n, x in a.fits[fid].params.items()} == \
               {n: x.value for n, x in b.fits[fid].params.items()}


def test_a_mapping_runs_like_its_file_and_its_errors_name_the_key(tmp_path: Path) -> None:
    import yaml

    p = _campaign(tmp_path, SPEC)
    from_file = fqcheck.run(p)
    mapping = yaml.safe_load(SPEC)
    from_dict = fqcheck.run(mapping, base_dir=p.parent)
    assert from_dict.spec_text == api.spec_text(mapping)
    for fid, f in from_file.fits.items():
        assert from_dict.fits[fid].params["zeta"].value == f.params["zeta"].value
    mapping["fits"] = {"f": {"response": "nope", "form": "second_order", "range": [0.3, 3]}}
    with pytest.raises(SpecError) as info:
        fqcheck.load(mapping, base_dir=p.parent)
    assert str(info.value).startswith("<spec>:") and info.value.key == "fits.f.response"


def test_run_with_out_writes_the_report(tmp_path: Path) -> None:
    p = _campaign(tmp_path, SPEC)
    fqcheck.run(p, out=tmp_path / "report")
    assert {f.name for f in (tmp_path / "report").iterdir()} >= {"report.pdf", "report.html",
                                                                 "results.json"}


def test_jupyter_displays(tmp_path: Path) -> None:
    res = fqcheck.run(_campaign(tmp_path, SPEC))
    html = res._repr_html_()
    assert "Matrix errors" in html and res.verdict in html and "muad:f_tp1" in html
    fit_html = res.fits["f_tp1"]._repr_html_()
    assert "second_order" in fit_html and "zeta" in fit_html and "in/lbf/s^2" in fit_html
    fr_html = res.responses["r_tp1"]._repr_html_()
    assert "gain in dB re 1 in/lbf" in fr_html and "<table>" in fr_html
    assert "<script" not in html + fit_html + fr_html
