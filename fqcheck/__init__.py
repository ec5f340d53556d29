"""fqcheck: flying-qualities checks from piloted frequency sweeps.

Data flow: spec -> data -> freqresp -> loes -> criteria -> compare -> report.

    import fqcheck
    results = fqcheck.run("specs/717_column.yaml")   # the Results `fqcheck run` reports
    spec = fqcheck.load("specs/717_column.yaml")     # `fqcheck validate`

``run`` and ``load`` are ``fqcheck.api``'s, imported on first use (by name, so that
``import fqcheck`` stays light and the package root depends on no stage).
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.1.0"

__all__ = ["__version__", "load", "run"]


def __getattr__(name: str) -> Any:
    if name in ("run", "load"):
        return getattr(importlib.import_module("fqcheck.api"), name)
    raise AttributeError(f"module 'fqcheck' has no attribute {name!r}")
