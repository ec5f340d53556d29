"""Rich displays in Jupyter: a FitResult as an HTML summary (``_repr_html_``)."""

from __future__ import annotations

from html import escape

import numpy as np

from fqcheck.loes.result import FitResult


def _num(x: float, digits: int = 5) -> str:
    return "&ndash;" if not np.isfinite(x) else f"{x:.{digits}g}"


def fit_html(fit: FitResult) -> str:
    """Form, range, cost and rating; every parameter with its value, standard error,
    units and status; the warnings."""
    status = "converged" if fit.converged else "NOT converged"
    head = (f"<b>FitResult {escape(fit.name)}</b>: form {escape(fit.form)} to "
            f"{escape(', '.join(fit.responses))} over {fit.range[0]:g}&ndash;{fit.range[1]:g} "
            f"rad/s; cost {_num(fit.cost, 4)} ({escape(fit.rating)}, "
            f"{escape(fit.convention.name)} convention), {status}")
    rows = []
    for p in fit.params.values():
        state = "fixed" if p.fixed else ("at bound" if p.at_bound else "free")
        rows.append(f"<tr><td>{escape(p.name)}</td><td>{_num(p.value)}</td>"
                    f"<td>{'' if p.fixed else _num(p.stderr, 3)}</td>"
                    f"<td>{escape(p.units)}</td><td>{state}</td></tr>")
    table = ("<table><thead><tr><th>parameter</th><th>value</th><th>std. error</th>"
             "<th>units</th><th></th></tr></thead><tbody>" + "".join(rows) + "</tbody></table>")
    warn = "".join(f"<li>{escape(w)}</li>" for w in fit.warnings)
    return f"<div>{head}{table}" + (f"<ul>{warn}</ul>" if warn else "") + "</div>"


__all__ = ["fit_html"]
