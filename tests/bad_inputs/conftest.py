"""Prints the size of the bad-input corpus at the end of the session."""

from __future__ import annotations

from typing import Any

import yaml

from bad_inputs.corpus import CASES_FILE


def pytest_terminal_summary(terminalreporter: Any) -> None:
    cases = yaml.safe_load(CASES_FILE.read_text(encoding="utf-8"))
    terminalreporter.write_line(f"bad-input corpus: {len(cases)} cases ({CASES_FILE.name})")
