"""The programme index: every campaign's verdict, what did not pass, links to the reports.

``write_index(outcomes, directory)`` writes ``index.json`` (machine-readable, schema below)
and ``index.html`` (the same as a table) atomically into ``directory``, the parent of the
report directories::

    {"fqcheck_version": str, "exit_code": int,
     "counts": {"pass", "fail", "inconclusive", "bad": int},
     "campaigns": [{"spec", "out", "title", "verdict" (null: bad input or a bug),
                    "exit_code", "items": [{"id", "outcome", "why"}], "counts", "error",
                    "up_to_date", "seconds", "cache_hits", "cache_misses"}]}
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

from fqcheck import __version__
from fqcheck.programme.runner import CampaignOutcome, programme_exit_code
from fqcheck.report.templating import environment

TEMPLATE = "index.html.j2"


def index_document(outcomes: Sequence[CampaignOutcome]) -> dict[str, object]:
    counts = {k: sum(o.verdict == k for o in outcomes) for k in ("pass", "fail", "inconclusive")}
    counts["bad"] = sum(o.verdict is None for o in outcomes)
    return {"fqcheck_version": __version__, "exit_code": programme_exit_code(outcomes),
            "counts": counts, "campaigns": [o.as_dict() for o in outcomes]}


def _write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_index(outcomes: Sequence[CampaignOutcome], directory: Path) -> tuple[Path, Path]:
    """``index.json`` and ``index.html`` in ``directory`` (links relative to it)."""
    directory.mkdir(parents=True, exist_ok=True)
    doc = index_document(outcomes)
    campaigns = []
    for o in outcomes:
        link = os.path.relpath(o.out, directory)
        campaigns.append({**o.as_dict(), "link": Path(link).as_posix()})
    html = environment().get_template(TEMPLATE).render(
        n=len(outcomes), counts=doc["counts"], version=__version__,
        exit_code=doc["exit_code"], campaigns=campaigns)
    js, hp = directory / "index.json", directory / "index.html"
    _write(js, json.dumps(doc, indent=1, ensure_ascii=False) + "\n")
    _write(hp, html)
    return js, hp
