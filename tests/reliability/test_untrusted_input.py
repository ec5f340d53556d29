"""Untrusted input: a spec or data file from someone else must not run code, inject markup
into the report, make the PDF renderer fetch anything or read files outside the campaign."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from fqcheck import cli, pipeline
from fqcheck.errors import DataError, ReportError, SpecError
from fqcheck.report import pdf
from reliability.csvgen import write_csv

SCRIPT = "<script>alert('spec')</script>"
IMG = "<img src=file:///etc/passwd>"
HOSTILE = f"""\
fqcheck: 1
title: "Hostile {SCRIPT}"
aircraft: "{IMG}"
purpose: "</td></tr></table><iframe src='http://127.0.0.1:9/x'></iframe>"
data_date: "<style>@import url(file:///etc/shadow);</style>"
datasets:
  col:
    model: {{num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    condition: {{config: "<b onmouseover=alert(1)>cruise</b>", V_tas_mps: 230}}
    description: "<link rel=stylesheet href=file:///etc/passwd>"
responses:
  col: {{dataset: col}}
fits:
  col: {{response: col, form: second_order, range: [0.3, 30]}}
checks:
  - {{criterion: muad, fit: col, id: "{IMG}"}}
  - {{criterion: equivalent_time_delay, fit: col, id: "{SCRIPT}"}}
"""


@pytest.mark.parametrize("tag", [
    '!!python/object/apply:os.system ["touch {marker}"]',
    '!!python/object/new:os.system ["touch {marker}"]',
    "!!python/name:os.system ''",
    '!!python/object/apply:subprocess.call [["touch", "{marker}"]]',
])
def test_python_tags_are_errors_and_never_run(tmp_path: Path, tag: str) -> None:
    marker = tmp_path / "PWNED"
    spec = tmp_path / "specs" / "s.yaml"
    spec.parent.mkdir()
    spec.write_text("fqcheck: 1\ntitle: t\ndatasets:\n  m:\n    model: {num: [1], den: [1, 1]}\n"
                    f"    condition: {{config: {tag.format(marker=marker)}}}\n")
    with pytest.raises(SpecError) as info:
        pipeline.load(spec)
    assert info.value.line == 6
    assert info.value.key == "datasets.m.condition.config"
    assert "is not allowed" in info.value.message
    assert not marker.exists()


def test_report_escapes_spec_strings_and_fetches_nothing(
        tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    fetched: list[str] = []
    real_fetch = pdf.SafeURLFetcher.fetch

    def spy(self: pdf.SafeURLFetcher, url: str, headers: object = None) -> object:
        fetched.append(url)
        return real_fetch(self, url, headers)

    monkeypatch.setattr(pdf.SafeURLFetcher, "fetch", spy)
    spec = tmp_path / "specs" / "hostile.yaml"
    spec.parent.mkdir()
    spec.write_text(HOSTILE)
    out = tmp_path / "out"
    rc = cli.main(["run", str(spec), "--out", str(out)])
    assert rc in (cli.EXIT_PASS, cli.EXIT_FAIL), capsys.readouterr().err
    html = (out / "report.html").read_text(encoding="utf-8")
    # the text is there, escaped ...
    assert "&lt;script&gt;alert(" in html
    assert "&lt;img src=file:///etc/passwd&gt;" in html
    # ... and no markup from the spec survives
    assert not re.search(r"<script", html, re.I)
    assert not re.search(r"<img[^>]*file:", html, re.I)
    assert not re.search(r"<iframe|<link[^>]*file:|<style>@import", html, re.I)
    assert "&lt;style&gt;@import url(file:///etc/shadow);&lt;/style&gt;" in html
    assert not re.search(r"<b onmouseover", html, re.I)
    # results.json keeps the strings verbatim (it is data, not markup)
    res = json.loads((out / "results.json").read_text())
    assert res["title"] == f"Hostile {SCRIPT}"
    assert {c["id"] for c in res["checks"]} == {IMG, SCRIPT}
    # the PDF renderer asked for nothing outside the run: data: URIs and its own templates
    assert all(u.startswith(("data:", pdf.TEMPLATE_SCHEME)) for u in fetched), fetched
    assert (out / "report.pdf").read_bytes().startswith(b"%PDF")


OUTSIDE = """\
fqcheck: 1
title: Data outside the campaign
{allow}datasets:
  flt:
    file: {file}
    channels:
      F: {{column: force}}
      d: {{column: pos}}
"""


@pytest.mark.parametrize("how", ["dotdot", "absolute"])
def test_outside_paths_refused_unless_allowed(tmp_path: Path, how: str) -> None:
    campaign = tmp_path / "campaign"
    (campaign / "specs").mkdir(parents=True)
    elsewhere = write_csv(tmp_path / "elsewhere" / "flight.csv")
    file = "../../elsewhere/flight.csv" if how == "dotdot" else str(elsewhere)
    spec = campaign / "specs" / "s.yaml"
    spec.write_text(OUTSIDE.format(allow="", file=file))
    with pytest.raises(SpecError) as info:
        pipeline.load(spec)
    assert info.value.key == "datasets.flt.file" and info.value.line == 5
    assert "outside the campaign directory" in info.value.message
    assert "allow_outside_paths: true" in (info.value.hint or "")

    spec.write_text(OUTSIDE.format(allow="allow_outside_paths: true\n", file=file))
    loaded = pipeline.load(spec)
    history = loaded.read_dataset("flt")
    assert history.sample_rate_hz == pytest.approx(50.0)
    assert history.duration_s == pytest.approx(60.0, abs=0.03)


def test_inside_path_with_dotdot_that_stays_inside_is_allowed(tmp_path: Path) -> None:
    campaign = tmp_path / "campaign"
    (campaign / "specs").mkdir(parents=True)
    write_csv(campaign / "data" / "flight.csv")
    spec = campaign / "specs" / "s.yaml"
    spec.write_text(OUTSIDE.format(allow="", file="../specs/../data/flight.csv"))
    assert pipeline.load(spec).read_dataset("flt").channels["F"].values.size == 3001


@pytest.mark.parametrize("url", ["file:///etc/passwd", "http://127.0.0.1:9/x.css",
                                 "fqcheck-template:../../../etc/passwd"])
def test_pdf_fetcher_refuses_outside_urls(url: str) -> None:
    with pytest.raises(ReportError):
        pdf.SafeURLFetcher().fetch(url.replace("fqcheck-template:", pdf.TEMPLATE_SCHEME))


LINKED = """\
fqcheck: 1
title: Links
{allow}datasets:
  flt:
    file: {file}
    channels:
      F: {{column: force}}
      d: {{column: pos}}
"""


def test_symlinks_are_resolved_before_the_outside_rule(tmp_path: Path) -> None:
    """What counts is where the bytes live: a link inside the campaign to a file inside it
    is read; a link to a file (or through a directory) outside is refused unless allowed."""
    campaign = tmp_path / "campaign"
    (campaign / "specs").mkdir(parents=True)
    inside = write_csv(campaign / "data" / "flight.csv")
    outside = write_csv(tmp_path / "elsewhere" / "flight.csv")
    (campaign / "data" / "inside.csv").symlink_to(inside)
    (campaign / "data" / "outside.csv").symlink_to(outside)
    (campaign / "data" / "away").symlink_to(outside.parent, target_is_directory=True)
    spec = campaign / "specs" / "s.yaml"
    spec.write_text(LINKED.format(allow="", file="../data/inside.csv"))
    assert pipeline.load(spec).read_dataset("flt").channels["F"].values.size == 3001
    for file in ("../data/outside.csv", "../data/away/flight.csv"):
        spec.write_text(LINKED.format(allow="", file=file))
        with pytest.raises(SpecError, match="outside the campaign directory") as info:
            pipeline.load(spec)
        assert info.value.key == "datasets.flt.file" and info.value.line == 5
        spec.write_text(LINKED.format(allow="allow_outside_paths: true\n", file=file))
        assert pipeline.load(spec).read_dataset("flt").channels["F"].values.size == 3001


@pytest.mark.parametrize("mat73", [False, True])
@pytest.mark.parametrize("kind", ["external_link", "external_storage", "virtual"])
def test_hdf5_reading_other_files_only_when_allowed(tmp_path: Path, kind: str,
                                                   mat73: bool) -> None:
    """External links, external storage and virtual datasets (HDF5 and MATLAB v7.3) are
    refused by default, even pointing inside the campaign; with allow_outside_paths the
    values are those of the other file (the generator's sweep, an independent truth)."""
    from reliability.csvgen import sweep_table
    from reliability.h5gen import raw_floats, write_h5

    campaign = tmp_path / "campaign"
    (campaign / "specs").mkdir(parents=True)
    other = (raw_floats(campaign / "data" / "pos.bin", sweep_table()["pos"])
             if kind == "external_storage" else
             write_h5(campaign / "data" / "other.h5", {"kind": "good"}))
    name = "flight.mat" if mat73 else "flight.h5"
    write_h5(campaign / "data" / name, {"kind": kind, "target": str(other), "mat73": mat73})
    spec = campaign / "specs" / "s.yaml"
    spec.write_text(LINKED.format(allow="", file=f"../data/{name}"))
    with pytest.raises(DataError, match=r"reading other files is refused|external link") as info:
        pipeline.load(spec).read_dataset("flt")
    assert info.value.key == "datasets.flt.channels.d.column"
    assert "allow_outside_paths: true" in (info.value.hint or "")
    spec.write_text(LINKED.format(allow="allow_outside_paths: true\n", file=f"../data/{name}"))
    got = pipeline.load(spec).read_dataset("flt").channels["d"].values
    np.testing.assert_array_equal(got, sweep_table()["pos"])


def test_output_survives_a_terminal_that_is_not_utf8(tmp_path: Path) -> None:
    """A name fqcheck cannot encode for the terminal is shown escaped, not a crash."""
    import os
    import subprocess
    import sys

    spec = tmp_path / "spécs" / "s.yaml"
    spec.parent.mkdir()
    spec.write_text("fqcheck: 1\ntitle: Café\ndatasets:\n  m: {model: {num: [1], den: [1, 1]}}\n",
                    encoding="utf-8")
    env = {**os.environ, "PYTHONIOENCODING": "ascii"}
    proc = subprocess.run([sys.executable, "-m", "fqcheck.cli", "validate", str(spec)],
                          capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "sp\\xe9cs" in proc.stdout and "valid" in proc.stdout
