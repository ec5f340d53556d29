"""Results -> stand-alone HTML report: the view model (``view``) through the template
(``templating``: jinja2, autoescape on, StrictUndefined).

Every string from the spec or the data reaches the page escaped; only the SVG that
``plots`` generated and the packaged CSS are inserted as markup.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import jinja2

from fqcheck.errors import RenderingBugError
from fqcheck.report import plots
from fqcheck.report.results import Results
from fqcheck.report.templating import TEMPLATE, environment
from fqcheck.report.view import view_model


def render_template(model: Mapping[str, Any]) -> str:
    """The report template filled with a view model."""
    try:
        return environment().get_template(TEMPLATE).render(**model)
    except jinja2.TemplateError as exc:
        raise RenderingBugError(f"report template {TEMPLATE} failed: {exc}") from exc


def render_html(results: Results, envelopes: plots.Envelopes | None = None) -> str:
    """The stand-alone report: one HTML file, CSS and SVG figures inline, no external link."""
    return render_template(view_model(results, envelopes))
