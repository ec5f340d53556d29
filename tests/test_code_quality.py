"""The house rules as tests, so CI enforces them: ruff, mypy, and the import-linter
layer contracts of architecture.md (cli > pipeline > report > compare > criteria >
loes > freqresp > data; numeric stages import no spec, jinja2, weasyprint or matplotlib)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(*cmd: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)


def test_ruff_is_clean() -> None:
    r = _run(sys.executable, "-m", "ruff", "check", "fqcheck", "tests", "benchmarks", "examples")
    assert r.returncode == 0, r.stdout + r.stderr


def test_mypy_is_clean() -> None:
    r = _run(sys.executable, "-m", "mypy")
    assert r.returncode == 0, r.stdout + r.stderr


def test_layer_contracts_are_kept() -> None:
    r = _run(str(Path(sys.executable).with_name("lint-imports")))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2 kept, 0 broken" in r.stdout
