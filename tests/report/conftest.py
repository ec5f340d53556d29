"""Fixtures: a synthetic campaign (tests/report/synthetic.py) rendered once per session."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from synthetic import HOSTILE, make_results

from fqcheck.report.results import Results


@pytest.fixture(scope="session")
def results() -> Results:
    return make_results(n_conditions=1)


@pytest.fixture(scope="session")
def html(results: Results) -> str:
    from fqcheck.report.html import render_html

    return render_html(results)  # MUAD envelopes from fqcheck.criteria.muad


@pytest.fixture(scope="session")
def pdf_bytes(html: str) -> bytes:
    from fqcheck.report.pdf import render_pdf

    return render_pdf(html)


@pytest.fixture(scope="session")
def hostile_results() -> Results:
    return make_results(n_conditions=1, title=HOSTILE, aircraft=HOSTILE, hostile=HOSTILE)
