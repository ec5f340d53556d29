"""The whole suite: the stage cache goes to a fresh directory of the session, never to the
user's own (``$FQCHECK_CACHE_DIR`` is inherited by the CLI runs in subprocesses too)."""

from __future__ import annotations

import os
import shutil
import tempfile

import pytest

_CACHE = tempfile.mkdtemp(prefix="fqcheck-test-cache-")


def pytest_configure(config: pytest.Config) -> None:
    os.environ["FQCHECK_CACHE_DIR"] = _CACHE


def pytest_unconfigure(config: pytest.Config) -> None:
    shutil.rmtree(_CACHE, ignore_errors=True)
