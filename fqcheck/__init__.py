"""fqcheck: flying-qualities checks from piloted frequency sweeps.

Data flow: spec -> data -> freqresp -> loes -> criteria -> compare -> report.

    import fqcheck
    results = fqcheck.run("specs/717_column.yaml")   # the Results `fqcheck run` reports
    spec = fqcheck.load("specs/717_column.yaml")     # `fqcheck validate`

(``fqcheck.api``; imported on first use, so ``import fqcheck`` stays light.)
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

if TYPE_CHECKING:
    from fqcheck.api import load, run

__all__ = ["__version__", "load", "run"]


def __getattr__(name: str) -> Any:
    if name in ("run", "load"):
        from fqcheck import api

        return getattr(api, name)
    raise AttributeError(f"module 'fqcheck' has no attribute {name!r}")
