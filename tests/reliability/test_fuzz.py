"""Fuzzing: mutated specs and generated CSV files through the loader and the pipeline.

Whatever the input, the only exceptions that may escape are fqcheck's own (``FqcheckError``
subclasses), and each names the file it is about.  CI runs a bounded number of examples
(deterministic); a longer run draws fresh ones:

    FQCHECK_FUZZ_EXAMPLES=2000 python -m pytest -q tests/reliability/test_fuzz.py

``FQCHECK_FUZZ_EXAMPLES`` is the total over the four tests (split 40/20/25/15 %); with it
set, results are also rendered to HTML (plots included).  docs/reliability.md records runs.
"""

from __future__ import annotations

import copy
import math
import os
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from fqcheck import pipeline
from fqcheck.data.readers import load_time_history
from fqcheck.errors import FqcheckError
from fqcheck.report.json_out import dumps_results
from reliability.csvgen import corrupted_csv

TOTAL = int(os.environ.get("FQCHECK_FUZZ_EXAMPLES", "160"))
LONG = "FQCHECK_FUZZ_EXAMPLES" in os.environ
SHARE = {"spec": 0.40, "text": 0.20, "csv_reader": 0.25, "csv_pipeline": 0.15}


def _settings(kind: str) -> Any:
    return settings(max_examples=max(5, int(TOTAL * SHARE[kind])), deadline=None,
                    database=None, derandomize=not LONG,
                    suppress_health_check=list(HealthCheck))


MODEL_SPEC: dict[str, Any] = {
    "fqcheck": 1,
    "title": "Fuzz base",
    "settings": {"coherence_threshold": 0.6, "omega": {"min": 0.1, "max": 40,
                                                       "points_per_decade": 20}},
    "datasets": {
        "col": {"model": {"num": [41.616], "den": [1, 16.728, 416.16], "delay": 0.01},
                "condition": {"config": "cruise", "V_tas_mps": 230}},
        "sp": {"model": {"num": [3.0, 2.1], "den": [1, 2.8, 4.0], "delay": 0.05},
               "condition": {"config": "cruise", "V_tas_mps": 120}},
    },
    "responses": {"col": {"dataset": "col"}, "sp": {"dataset": "sp",
                                                   "omega": {"min": 0.2}}},
    "fits": {
        "col": {"response": "col", "form": "second_order", "range": [0.3, 30],
                "fixed": {"tau": 0.01}},
        "sp": {"response": "sp", "form": "pitch_rate_sp", "range": [0.3, 10],
               "bounds": {"tau": [0, 0.3]}},
    },
    "checks": [
        {"criterion": "muad", "fit": "col"},
        {"criterion": "equivalent_time_delay", "fit": "sp"},
        {"criterion": "cap", "fit": "sp", "options": {"required_level": 2}},
        {"criterion": "bandwidth", "response": "sp",
         "boundaries": {"equivalent_time_delay.level_1.tau": [None, 0.12]}},
    ],
    "comparisons": [{"kind": "redesign_transparency", "baseline": "col", "candidate": "sp",
                     "tolerances": {"band": [0.5, 8]}}],
}

SCALARS = st.one_of(
    st.none(), st.booleans(), st.integers(-10**6, 10**6),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, -1, 1e-300, 1e300, 0.3, 30, 2, "", "col", "sp", "second_order",
                     "fits.col.zeta", "phugoid.x.omega", "fits.sp.sp", "../x.csv", "nan"]),
    st.text(max_size=12),
)
VALUES = st.recursive(SCALARS, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=8), inner, max_size=3)),
    max_leaves=6)


def _paths(node: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out = [prefix] if prefix else []
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, (*prefix, i))
    return out


def _parent(doc: Any, path: tuple[Any, ...]) -> Any:
    for p in path[:-1]:
        doc = doc[p]
    return doc


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


@st.composite
def mutated_specs(draw: st.DrawFn) -> dict[str, Any]:
    """The base spec after 1-3 random deletions, renames, type swaps or perturbations of
    numbers (the last often leave the spec valid, so the pipeline runs on odd values)."""
    doc = copy.deepcopy(MODEL_SPEC)
    for _ in range(draw(st.integers(1, 3))):
        op = draw(st.sampled_from(["perturb", "perturb", "perturb", "delete", "rename",
                                   "swap", "duplicate"]))
        paths = _paths(doc)
        if op == "perturb":
            paths = [p for p in paths if _is_number(_parent(doc, p)[p[-1]])]
        if not paths:
            continue
        path = draw(st.sampled_from(paths))
        parent, last = _parent(doc, path), path[-1]
        if op == "perturb":
            factor = draw(st.sampled_from([-1.0, 0.0, 0.5, 0.9, 1.1, 2.0, 10.0, 1e6, 1e-6,
                                           1e14, 1e300, math.nan, math.inf]))
            parent[last] = parent[last] * factor
        elif op == "delete":
            del parent[last]
        elif op == "rename" and isinstance(parent, dict):
            new = draw(st.one_of(st.text(max_size=10), st.sampled_from(
                [last + "s", last[:-1], last.upper(), "col", "sp", "x.y", "1"])))
            parent[new] = parent.pop(last)
        elif op == "duplicate" and isinstance(parent, list):
            parent.append(copy.deepcopy(parent[last]))
        else:
            parent[last] = draw(VALUES)
    return doc


def _run_spec(path: Path) -> None:
    """load + run (+ results.json, and HTML in the long run); FqcheckErrors are fine."""
    stage = "load"
    try:
        spec = pipeline.load(path)
        stage = "run"
        results = pipeline.run(spec)
        dumps_results(results)
        if LONG:
            from fqcheck.report.html import render_html

            render_html(results)
        event(f"ran: verdict {results.verdict}")
    except FqcheckError as err:
        event(f"{type(err).__name__} in {stage}")
        assert err.file is not None, f"unlocated error: {err!r}"
        assert "\n" not in str(err), f"multi-line message: {err}"


def _write(tmp: Path, text: str, name: str = "s.yaml") -> Path:
    spec = tmp / "specs" / name
    spec.parent.mkdir(parents=True, exist_ok=True)
    spec.write_text(text, encoding="utf-8")
    return spec


def _tmpdir(tmp_path_factory: Any) -> Path:
    return Path(tmp_path_factory.mktemp("fuzz"))


@_settings("spec")
@given(doc=mutated_specs())
def test_fuzz_mutated_specs(doc: dict[str, Any], tmp_path_factory: Any) -> None:
    text = yaml.safe_dump(doc, sort_keys=False, allow_unicode=True)
    _run_spec(_write(_tmpdir(tmp_path_factory), text))


BASE_TEXT = yaml.safe_dump(MODEL_SPEC, sort_keys=False)


@_settings("text")
@given(edits=st.lists(st.tuples(st.integers(0, len(BASE_TEXT)), st.integers(0, 8),
                                st.text(alphabet=st.characters(codec="utf-8"), max_size=6)),
                      min_size=1, max_size=5))
def test_fuzz_spec_text(edits: list[tuple[int, int, str]], tmp_path_factory: Any) -> None:
    """Raw text edits (YAML syntax breaks, stray tabs, colons, quotes, control characters)."""
    text = BASE_TEXT
    for pos, n_del, insert in edits:
        text = text[:pos] + insert + text[pos + n_del:]
    _run_spec(_write(_tmpdir(tmp_path_factory), text))


CELLS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-10**9, 10**9).map(str),
    st.sampled_from(["", "nan", "NaN", "inf", "-inf", "1e999", "1,5", "0x10", " ", "#", '"',
                     "1e-320", "-0", "true"]),
    st.text(max_size=6),
)


@st.composite
def csv_texts(draw: st.DrawFn) -> str:
    """Random CSV: a corrupted sweep, or garbage rows with random (or random-ish) time."""
    if draw(st.booleans()):
        recipe: dict[str, Any] = {"duration_s": draw(st.sampled_from([0.04, 1.0, 20.0])),
                                  "rate_hz": draw(st.sampled_from([2.0, 20.0, 50.0]))}
        t_end = recipe["duration_s"]
        t_at = st.floats(0, t_end)
        for key, strat in (("delete_rows", st.tuples(t_at, t_at).map(sorted)),
                           ("swap_rows_at", t_at), ("repeat_row_at", t_at),
                           ("truncate_row_at", t_at), ("jitter", st.floats(0, 0.5)),
                           ("drop_column", st.sampled_from(["time", "force", "pos"])),
                           ("replace_with_noise", st.just("pos"))):
            if draw(st.integers(0, 4)) == 0:
                recipe[key] = strat.map(list) if key == "delete_rows" else strat
                recipe[key] = draw(recipe[key])
        if draw(st.integers(0, 2)) == 0:
            recipe["set"] = [{"column": draw(st.sampled_from(["time", "force", "pos"])),
                              "t": draw(t_at), "value": draw(CELLS)}
                             for _ in range(draw(st.integers(1, 3)))]
            if "drop_column" in recipe:
                recipe["set"] = [s for s in recipe["set"] if s["column"] != recipe["drop_column"]]
        text = corrupted_csv(recipe)
        if draw(st.integers(0, 5)) == 0:  # truncated file
            text = text[: draw(st.integers(0, len(text)))]
        return text
    n = draw(st.integers(0, 40))
    kind = draw(st.sampled_from(["uniform", "random", "cells"]))
    if kind == "uniform":
        t = [repr(k * 0.05) for k in range(n)]
    elif kind == "random":
        t = [repr(x) for x in draw(st.lists(st.floats(-1e3, 1e3), min_size=n, max_size=n))]
    else:
        t = draw(st.lists(CELLS, min_size=n, max_size=n))
    rows = [",".join([t[i], draw(CELLS), draw(CELLS)]) for i in range(n)]
    header = draw(st.sampled_from(["time,force,pos", "time;force;pos", "time,force",
                                   "#c\ntime,force,pos", "", "time,time,pos", "time,,pos"]))
    return "\n".join([header, *rows]) + draw(st.sampled_from(["", "\n", "\n\n", "\r\n"]))


@_settings("csv_reader")
@given(text=csv_texts(), declared=st.sampled_from([None, 50.0, 20.0]),
       segments=st.sampled_from([None, [[0, 0.5]], [[0.1, 0.3], [0.5, 0.9]], [[5, 15]]]),
       delay=st.sampled_from([0.0, 0.02, -0.05, 1e9]))
def test_fuzz_csv_reader(text: str, declared: float | None, segments: Any, delay: float,
                         tmp_path_factory: Any) -> None:
    path = _tmpdir(tmp_path_factory) / "f.csv"
    path.write_text(text, encoding="utf-8")
    try:
        h = load_time_history(path, name="f", channels={
            "F": {"column": "force"}, "d": {"column": "pos", "delay": delay}},
            segments=segments, sample_rate_hz=declared)
    except FqcheckError as err:
        assert err.file is not None, f"unlocated error: {err!r}"
        return
    # what loads is sound: finite, uniformly sampled, segments inside the record
    assert h.time_s.size >= 2 and np.all(np.diff(h.time_s) > 0)
    for ch in h.channels.values():
        assert ch.values.shape == h.time_s.shape and np.all(np.isfinite(ch.values))
    assert h.segments[0][0] == 0 and h.segments[-1][1] == h.time_s.size


CSV_SPEC = """\
fqcheck: 1
title: CSV fuzz
datasets:
  flt:
    file: ../data/f.csv
    channels:
      F: {{column: force}}
      d: {{column: pos}}
{segments}responses:
  r: {{dataset: flt, input: F, output: d}}
fits:
  f: {{response: r, form: second_order, range: [{lo}, {hi}]}}
checks:
  - {{criterion: muad, fit: f}}
"""


@st.composite
def plausible_csv(draw: st.DrawFn) -> str:
    """A 20 s sweep with at most one corruption (or any generated CSV, one time in four)."""
    if draw(st.integers(0, 3)) == 0:
        return draw(csv_texts())
    recipe: dict[str, Any] = {"duration_s": 20.0,
                              "rate_hz": draw(st.sampled_from([10.0, 20.0, 50.0]))}
    t_at = st.floats(0, 20.0)
    choice = draw(st.sampled_from(["none", "none", "noise", "set", "delete", "jitter"]))
    if choice == "noise":
        recipe["replace_with_noise"] = "pos"
    elif choice == "set":
        recipe["set"] = [{"column": draw(st.sampled_from(["force", "pos"])), "t": draw(t_at),
                          "value": draw(CELLS)}]
    elif choice == "delete":
        recipe["delete_rows"] = sorted([draw(t_at), draw(t_at)])
    elif choice == "jitter":
        recipe["jitter"] = draw(st.floats(0, 0.1))
    return corrupted_csv(recipe)


@_settings("csv_pipeline")
@given(text=plausible_csv(), lo=st.sampled_from([0.3, 1.0, 1.5, 0.01]),
       hi=st.sampled_from([30.0, 10.0, 5.0, 1000.0]),
       segments=st.sampled_from(["", "    segments: [[0, 10], [10.5, 19.5]]\n"]))
def test_fuzz_csv_pipeline(text: str, lo: float, hi: float, segments: str,
                           tmp_path_factory: Any) -> None:
    tmp = _tmpdir(tmp_path_factory)
    (tmp / "data").mkdir()
    (tmp / "data" / "f.csv").write_text(text, encoding="utf-8")
    _run_spec(_write(tmp, CSV_SPEC.format(lo=lo, hi=hi, segments=segments)))
