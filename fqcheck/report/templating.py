"""The report's packaged templates and the jinja2 environment (autoescape on, StrictUndefined)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import jinja2

from fqcheck.errors import RenderingBugError
from fqcheck.report.summary import sig

TEMPLATE = "report.html.j2"


STYLESHEET = "report.css"


def template_text(name: str) -> str:
    """A packaged template resource (``fqcheck._templates``; the source tree's
    ``templates/`` when running from a checkout that is not installed)."""
    try:
        return resources.files("fqcheck._templates").joinpath(name).read_text("utf-8")
    except (ModuleNotFoundError, FileNotFoundError):
        pass
    local = Path(__file__).resolve().parents[2] / "templates" / name
    try:
        return local.read_text("utf-8")
    except OSError as exc:
        raise RenderingBugError(f"report template {name!r} not found (broken installation)"
                           ) from exc


def environment() -> jinja2.Environment:
    """Autoescape for every template, undefined names are errors."""
    env = jinja2.Environment(
        loader=jinja2.FunctionLoader(template_text),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters["num"] = sig  # constants as stated: 0.02, 25, 50
    return env
