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
    "responses", "comparisons.*.ratio", "comparisons.*.reasons", "fqcheck_version", "run",
    "versions", "spec", "purpose", "boundaries", "checks.*.boundaries", "checks.*.reason",
    "fits.*.message", "fits.*.warnings", "findings.*.message", "convention.description",
    "checks.*.why", "checks.*.resolve", "comparisons.*.resolve",
    "comparisons.*.components.*.sentence", "comparisons.*.components.*.resolve",
)
# (rel, abs) per key, first match wins. Set from what the supported stack can move: the
# campaigns run with the lowest releases of constraints-min.txt (numpy 1.26, scipy 1.11)
# and the newest (numpy 2.4, scipy 1.17) differ by at most 4e-8 relative in a fitted
# value, 5e-9 in a standard error, 2e-9 absolute in a correlation and 1.3e-7 deg / 2e-8 dB
# on a LOES curve. Each tolerance is 10-100x that, in the metric that suits the quantity:
# relative for values that are never near zero, absolute for correlations (in [-1, 1]),
# differences, margins and curves in dB and degrees, which are near zero as often as not.
GOLDEN_TOLERANCES = {
    # errors: a phugoid whose noise model does not settle (717_column orig_climb) carries
    # another BLAS's last bits into its error at 4e-5 (numpy 1.26 against 2.4), and from
    # there into the errors of the fits fixed from it and of their comparisons
    "fits.*.params.*.stderr": (1e-4, 1e-12),
    "fits.*.params.*": (1e-6, 1e-10),
    "fits.*.correlation.*": (0.0, 1e-6),
    "fits.*.cost": (1e-6, 1e-9),
    "fits.*.per_response.*.cost": (1e-6, 1e-9),
    "fits.*.per_response.*_db": (0.0, 1e-5),
    "fits.*.per_response.*_deg": (0.0, 1e-5),
    "fits.*.muad.*": (1e-6, 1e-6),
    "checks.*.margin": (0.0, 1e-6),
    "checks.*.values.*": (1e-6, 1e-7),
    "comparisons.*.param_differences.*.difference": (0.0, 1e-5),
    "comparisons.*.param_differences.*.sigma": (1e-4, 1e-9),
    "comparisons.*.param_differences.*.resolvable": (1e-4, 1e-9),
    "comparisons.*.param_differences.*": (1e-6, 1e-9),
    "comparisons.*.details.*": (1e-6, 1e-6),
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
