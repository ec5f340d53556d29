"""Where the SIDPAC reference records are, and what a test does when they are absent.

The records are public flight-test and simulation data (``../shared/data/sidpac/``
beside the project root, as CI has them; ``FQCHECK_SIDPAC`` overrides the folder). They
are never copied into the repository. A test that needs one skips when it is absent,
except under CI (``CI`` set to true), where an absent record is a failure: CI must not
go green by skipping the only tests against data nobody here wrote.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SIDPAC = Path(os.environ.get("FQCHECK_SIDPAC", ROOT.parent / "shared" / "data" / "sidpac"))


def under_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() in {"1", "true", "yes"}


def sidpac_file(name: str) -> Path:
    """The path of SIDPAC record ``name``; skip (fail under CI) when it is absent."""
    path = SIDPAC / name
    if not path.is_file():
        message = f"SIDPAC reference record {path} is absent"
        if under_ci():
            pytest.fail(f"{message}; CI must run the tests against it", pytrace=False)
        pytest.skip(message)
    return path
