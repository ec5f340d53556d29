"""Versions of the software behind a report (provenance appendix and results.json)."""

from __future__ import annotations

import platform
from importlib import metadata

from fqcheck import __version__
from fqcheck.report.results import Results

#: Distributions whose versions every report names (import name -> distribution name).
REPORTED = {
    "numpy": "numpy",
    "scipy": "scipy",
    "control": "control",
    "matplotlib": "matplotlib",
    "weasyprint": "weasyprint",
    "jinja2": "Jinja2",
}


def software_versions(results: Results) -> dict[str, str]:
    """``results.versions`` (what the pipeline recorded) completed with fqcheck, python and
    the distributions in ``REPORTED`` that it did not name; "not installed" if absent."""
    out = {"fqcheck": __version__, "python": platform.python_version()}
    out.update(results.versions)
    for key, dist in REPORTED.items():
        if key not in out:
            try:
                out[key] = metadata.version(dist)
            except metadata.PackageNotFoundError:
                out[key] = "not installed"
    return out
