"""Rich displays in Jupyter: Results as an HTML summary (``_repr_html_``): the campaign's
verdict, every check and comparison with its outcome, the fits."""

from __future__ import annotations

from html import escape

import numpy as np

from fqcheck.report.results import Results

COLOURS = {"pass": "#1a7f37", "fail": "#cf222e", "inconclusive": "#9a6700"}


def _outcome(o: str) -> str:
    return f'<b style="color:{COLOURS.get(o, "inherit")}">{escape(o)}</b>'


def results_html(results: Results) -> str:
    head = (f"<b>{escape(results.title)}</b> ({escape(results.spec_path)}): the claim is "
            f"{_outcome(results.verdict)}")
    rows = [f"<tr><td>check</td><td>{escape(v.id)}</td><td>{_outcome(v.result)}</td>"
            f"<td>{'required' if v.required else 'informational'}</td></tr>"
            for v in results.checks]
    rows += [f"<tr><td>comparison</td><td>{escape(c.id)}</td><td>{_outcome(c.verdict)}</td>"
             f"<td>{'required' if c.required else 'informational'}</td></tr>"
             for c in results.comparisons]
    items = ("<table><thead><tr><th></th><th>id</th><th>outcome</th><th></th></tr></thead>"
             "<tbody>" + "".join(rows) + "</tbody></table>")
    fits = "".join(
        f"<tr><td>{escape(f.name)}</td><td>{escape(f.form)}</td>"
        f"<td>{f.cost:.4g}</td><td>{escape(f.rating)}</td></tr>"
        if np.isfinite(f.cost) else
        f"<tr><td>{escape(f.name)}</td><td>{escape(f.form)}</td><td>&ndash;</td>"
        f"<td>{escape(f.rating)}</td></tr>" for f in results.fits.values())
    fit_table = ("<table><thead><tr><th>fit</th><th>form</th><th>cost</th><th>rating</th>"
                 "</tr></thead><tbody>" + fits + "</tbody></table>") if fits else ""
    return f"<div>{head}{items}{fit_table}</div>"


__all__ = ["results_html"]
