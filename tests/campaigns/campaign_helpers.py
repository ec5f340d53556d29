"""Run an example campaign once (spec in specs/, report into a temporary directory)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import yaml

from fqcheck import pipeline

ROOT = Path(__file__).resolve().parents[2]

# results.json keys that are text, provenance or big arrays, not numbers to pin
GOLDEN_DROP = (
    "responses", "comparisons.*.ratio", "comparisons.*.reasons", "fqcheck_version",
    "versions", "spec", "purpose", "boundaries", "checks.*.boundaries", "checks.*.reason",
    "fits.*.message", "fits.*.warnings", "findings.*.message", "convention.description",
)
GOLDEN_TOLERANCES = {
    "fits.*.params.*.stderr": (1e-3, 1e-9),
    "fits.*.params.*.value": (1e-5, 1e-9),
    "fits.*.cost": (1e-4, 1e-9),
    "fits.*.muad.*": (1e-4, 1e-6),
    "checks.*.values.*": (1e-5, 1e-9),
    "checks.*.margin": (1e-5, 1e-9),
    "comparisons.*.param_differences.*": (1e-4, 1e-9),
    "*": (1e-6, 1e-9),
}


def run_campaign(name: str, out: Path) -> tuple[dict[str, Any], Path]:
    """Run ``specs/<name>.yaml`` writing its report to ``out``; (results.json, out)."""
    pipeline.run_to(ROOT / "specs" / f"{name}.yaml", out)
    return json.loads((out / "results.json").read_text()), out


def truth(campaign: str) -> dict[str, Any]:
    """examples/<campaign>/truth.yaml: the generating truth of every record."""
    return yaml.safe_load((ROOT / "examples" / campaign / "truth.yaml").read_text())


def params(results: dict[str, Any], fit: str) -> dict[str, float]:
    return {k: p["value"] for k, p in results["fits"][fit]["params"].items()}


def comparison(results: dict[str, Any], cid: str) -> dict[str, Any]:
    return next(c for c in results["comparisons"] if c["id"] == cid)


def assert_pdf(out: Path) -> None:
    pdf = out / "report.pdf"
    assert pdf.stat().st_size > 10_000
    assert pdf.read_bytes()[:5] == b"%PDF-"
