"""Golden-file regression checks with per-key numeric tolerances (pytest-regressions style).

    check_golden(actual, "simona", tolerances={"fits.*.params.*.value": (1e-3, 1e-6)})

``actual`` (a JSON-like dict) is flattened to dotted keys (``fits.column.params.omega.value``;
list items by index, ``checks.0.level``); keys matching a ``drop`` glob and numeric lists
longer than ``max_list`` (responses' omega/gain arrays and the like) are left out. The
golden file is ``tests/golden/<name>.json``. A number matches when
``|a - g| <= max(abs, rel * |g|)`` with the (rel, abs) of the first glob in ``tolerances``
that matches its key (fnmatch; insertion order), else ``default``; anything else must be
equal. Missing or extra keys fail.

The file is (re)written only when the environment variable FQCHECK_UPDATE_GOLDEN=1 is
set, and a rewrite always fails the test, naming the file: a new golden is reviewed
(``git diff tests/golden``) and committed on purpose, never accepted by a green run. A
golden that would be written unchanged passes.
"""

from __future__ import annotations

import fnmatch
import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

GOLDEN_DIR = Path(__file__).parent / "golden"
ENV = "FQCHECK_UPDATE_GOLDEN"


def flatten(obj: Any, prefix: str = "", *, drop: Sequence[str] = (), max_list: int = 20
            ) -> dict[str, Any]:
    """Dotted-key view of a JSON-like value without the dropped keys and big numeric lists."""
    out: dict[str, Any] = {}
    if prefix and any(fnmatch.fnmatchcase(prefix, pat) for pat in drop):
        return out
    if isinstance(obj, Mapping):
        for k, v in obj.items():
            out.update(flatten(v, f"{prefix}.{k}" if prefix else str(k), drop=drop,
                               max_list=max_list))
        if not obj and prefix:
            out[prefix] = {}
        return out
    if isinstance(obj, list | tuple):
        numeric = all((isinstance(x, int | float) and not isinstance(x, bool)) or x is None
                      for x in obj)
        if numeric and len(obj) > max_list:
            return out
        if numeric:
            out[prefix] = list(obj)
            return out
        for i, v in enumerate(obj):
            out.update(flatten(v, f"{prefix}.{i}", drop=drop, max_list=max_list))
        if not obj:
            out[prefix] = []
        return out
    out[prefix] = obj
    return out


def _close(a: Any, g: Any, rel: float, abs_: float) -> bool:
    if isinstance(g, bool) or isinstance(a, bool) or g is None or a is None:
        return a == g
    if isinstance(g, int | float) and isinstance(a, int | float):
        if math.isnan(g) or math.isnan(a):
            return math.isnan(g) and math.isnan(a)
        return abs(a - g) <= max(abs_, rel * abs(g))
    if isinstance(g, list) and isinstance(a, list):
        return len(a) == len(g) and all(_close(x, y, rel, abs_) for x, y in zip(a, g, strict=True))
    return bool(a == g)


def _tolerance(key: str, tolerances: Mapping[str, tuple[float, float]],
               default: tuple[float, float]) -> tuple[float, float]:
    for pat, tol in tolerances.items():
        if fnmatch.fnmatchcase(key, pat):
            return tol
    return default


def check_golden(
    actual: Mapping[str, Any],
    name: str,
    tolerances: Mapping[str, tuple[float, float]] | None = None,
    *,
    drop: Sequence[str] = (),
    default: tuple[float, float] = (1e-9, 1e-12),
    max_list: int = 20,
    directory: Path = GOLDEN_DIR,
) -> None:
    """Compare ``actual`` with the golden file ``<directory>/<name>.json`` (AssertionError)."""
    flat = flatten(actual, drop=drop, max_list=max_list)
    path = directory / f"{name}.json"
    if os.environ.get(ENV) == "1":
        text = json.dumps(flat, indent=1, sort_keys=True, allow_nan=True) + "\n"
        if path.exists() and path.read_text() == text:
            return
        directory.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        raise AssertionError(f"golden file {path} rewritten ({ENV}=1): review it with "
                             f"'git diff {path}', then run the tests again without {ENV}")
    if not path.exists():
        raise AssertionError(f"no golden file {path}; run with {ENV}=1 to create it")
    golden = json.loads(path.read_text())
    problems: list[str] = []
    missing = sorted(set(golden) - set(flat))
    extra = sorted(set(flat) - set(golden))
    problems += [f"missing key {k}" for k in missing[:20]]
    problems += [f"new key {k}" for k in extra[:20]]
    for key in sorted(set(golden) & set(flat)):
        rel, abs_ = _tolerance(key, tolerances or {}, default)
        if not _close(flat[key], golden[key], rel, abs_):
            problems.append(f"{key}: {flat[key]!r} != golden {golden[key]!r} "
                            f"(rel {rel:g}, abs {abs_:g})")
    if problems:
        raise AssertionError(f"{len(problems)} difference(s) from {path.name} "
                             f"(set {ENV}=1 to accept):\n  " + "\n  ".join(problems[:40]))
