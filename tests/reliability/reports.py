"""What the killed-run and interrupt tests look at: a report directory's files, whether
they are a complete report, and what a run left beside it."""

from __future__ import annotations

import json
from pathlib import Path

from fqcheck.report.atomic import MARKER
from tests.reliability.model_spec import model_spec

KILLABLE = Path(__file__).with_name("killable_run.py")
SPEC = model_spec("Killed-run test")
NAMES = (MARKER, "report.pdf", "report.html", "results.json")


def report_files(out: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(out.iterdir())}


def is_complete(files: dict[str, bytes]) -> bool:
    """The marker and the three files, a PDF that ends, results.json with a verdict."""
    if sorted(files) != sorted(NAMES):
        return False
    pdf = files["report.pdf"]
    if not (pdf.startswith(b"%PDF") and pdf.rstrip().endswith(b"%%EOF")):
        return False
    return json.loads(files["results.json"])["verdict"] == "pass"


def hidden_leftovers(parent: Path) -> list[str]:
    return sorted(p.name for p in parent.iterdir() if p.name.startswith(".out."))


def visible(parent: Path) -> list[str]:
    return sorted(p.name for p in parent.iterdir() if not p.name.startswith("."))
