"""View of the LOES fits: one figure each (Bode beside mismatch), the parameters with their
standard errors and units (K's from the response's units), the checks on the fit."""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from fqcheck.loes.result import FitResult
from fqcheck.report import names, plots, summary
from fqcheck.report.numbering import Counter, Figures
from fqcheck.report.results import Results
from fqcheck.report.words import mend, sentence


def slug(s: str) -> str:
    """An HTML id fragment: ASCII alphanumerics kept, everything else hex-escaped."""
    return "".join(c if c.isascii() and c.isalnum() else f"_{ord(c):x}" for c in s)


def relative_degree(fit: FitResult) -> int:
    """deg(den) - deg(num) of the LOES, from its gain slope far above every root."""
    try:
        h = np.abs(np.asarray(fit.evaluate(np.array([1e5, 1e6]), 0), dtype=complex))
    except Exception:  # a fit that cannot be evaluated has no slope to read
        return 0
    if not np.all(np.isfinite(h)) or np.any(h == 0):
        return 0
    return round(-math.log10(h[1] / h[0]))


def param_units(fit: FitResult, name: str, results: Results) -> str:
    """The parameter's units; for the gain K those of the response times (rad/s)^r."""
    p = fit.params[name]
    if p.units:
        return names.units_text(p.units)
    if name != "K":
        return names.quantity_info(name)[1]
    fr = results.responses.get(fit.responses[0]) if fit.responses else None
    units = plots.ratio_units(fr.output_units, fr.input_units) if fr is not None else ""
    return names.k_units(units, relative_degree(fit))


def param_rows(fit: FitResult, results: Results) -> list[dict[str, str]]:
    rows = []
    for name, p in fit.params.items():
        status = "fixed" if p.fixed else ("at bound" if p.at_bound else "free")
        if p.fixed and p.source:  # where the value comes from, with its propagated error
            status = f"fixed from {p.source}"
            value, err = (names.value_pm(p.value, p.stderr) if math.isfinite(p.stderr)
                          else (names.fixed(p.value, ("sig", 4)), "–"))
            bounds = "–"
        elif p.fixed:
            value, err, bounds = names.fixed(p.value, ("sig", 4)), "–", "–"
        else:
            value, err = names.value_pm(p.value, p.stderr)
            if math.isinf(p.min) and math.isinf(p.max):
                bounds = "none"
            else:
                bounds = f"{summary.sig(p.min, 3)} to {summary.sig(p.max, 3)}"
        rows.append({"name": names.symbol(name), "value": value, "stderr": err,
                     "units": param_units(fit, name, results), "bounds": bounds,
                     "status": status, "flag": "at-bound" if p.at_bound else ""})
    return rows


def _column_keys(fit: FitResult) -> dict[str, str]:
    """Column key -> parameter name: a parameter of the i-th response of a simultaneous fit
    ('qx_climb.K') is column '#i.K', so that the same parameter of every fit of the form
    shares one column."""
    out = {}
    for name in fit.params:
        response, dot, own = name.partition(".")
        if dot and response in fit.responses:
            out[f"#{fit.responses.index(response)}.{own}"] = name
        else:
            out[name] = name
    return out


def _column_head(key: str, fit: FitResult, results: Results, units: str) -> str:
    if not key.startswith("#"):
        return names.head(key, units)
    index, _, own = key[1:].partition(".")
    fr = results.responses.get(fit.responses[int(index)])
    sym = names.symbol(own) + (f" ({fr.output}/{fr.input})" if fr is not None else "")
    return f"{sym}, {units}" if units else sym


#: Parameter columns beyond which a LOES table is printed with the fits as columns.
MAX_PARAM_COLUMNS = 8


def loes_tables(results: Results, tables: Counter) -> list[dict[str, Any]]:
    """One table per LOES form, rows = fits, columns = parameters then cost (seed Table 1);
    a form with more than ``MAX_PARAM_COLUMNS`` parameters (a simultaneous fit) is
    printed transposed, one column per fit."""
    by_form: dict[str, list[FitResult]] = {}
    for fit in results.fits.values():
        by_form.setdefault(fit.form, []).append(fit)
    out = []
    for form, fits in by_form.items():
        columns = {f.name: _column_keys(f) for f in fits}
        keys: list[str] = []
        for f in fits:
            keys += [k for k in columns[f.name] if k not in keys]
        seen: dict[str, set[str]] = {}
        for f in fits:
            for k, n in columns[f.name].items():
                seen.setdefault(k, set()).add(param_units(f, n, results))
        # a column's units in its head when every fit of the table has the same ones,
        # else beside each value
        units = {k: next(iter(u)) for k, u in seen.items() if len(u) == 1}
        rows = []
        for f in fits:
            cells = []
            for k in keys:
                pname = columns[f.name].get(k)
                p = f.params.get(pname) if pname is not None else None
                own = ("" if k in units or p is None or pname is None
                       else param_units(f, pname, results))
                cells.append("" if p is None else names.fixed(p.value, ("sig", 4))
                             + (f" {own}" if own else "")
                             + ("†" if p.fixed else "") + ("‡" if p.at_bound else ""))
            rows.append({"fit": f.name, "anchor": f"fit-{slug(f.name)}", "cells": cells,
                         "cost": names.fixed(f.cost, ("sig", 3)), "rating": f.rating})
        heads = [_column_head(k, fits[0], results, units.get(k, "")) for k in keys]
        transposed = len(keys) > MAX_PARAM_COLUMNS
        out.append({"table": tables.next(f"LOES results, form {form}"), "heads": heads,
                    "rows": rows, "form": form, "transposed": transposed,
                    "by_param": [{"head": h, "cells": [r["cells"][j] for r in rows]}
                                 for j, h in enumerate(heads)] if transposed else []})
    return out


#: A fit's standard errors when they are not the random error's (Appendix B says what
#: those cover, once).
STDERR_NOTES = {
    "residual variance": (
        "Standard errors: 1 σ from the fit's residual scatter (no random error is known for "
        "this response, e.g. a model): they measure the mismatch, not a measurement error."),
}


def fit_view(fit: FitResult, results: Results, figures: Figures, tables: Counter,
             checks: Iterable[dict[str, Any]], envelopes: plots.Envelopes | None,
             muad: bool | None) -> dict[str, Any]:
    lo, hi = fit.range
    rng = f"{names.fixed(lo, ('sig', 3))}–{names.fixed(hi, ('sig', 3))} rad/s"
    figure = figures.add(
        f"Fit {fit.name}: gain |H|, phase ∠H and coherence γ² of the measured response "
        f"with the LOES (left); HOS − LOES mismatch ΔG, Δφ at the "
        f"{fit.convention.n_points} cost points"
        + (" with the MUAD envelopes" if envelopes is not None else "")
        + f" (right); fit range {rng} shaded, γ² < {fit.coherence_threshold:g} marked ×.",
        lambda: plots.fit_figure(fit, results.responses, envelopes))
    rows = param_rows(fit, results)
    corr = []
    if fit.correlation.shape == (len(fit.correlation_names),) * 2:
        for i, a in enumerate(fit.correlation_names):
            for j, b in enumerate(fit.correlation_names):
                if j > i and abs(fit.correlation[i, j]) >= 0.9 and not any(
                        a in w and b in w and "correlat" in w for w in fit.warnings):
                    corr.append((names.symbol(a), names.symbol(b),
                                 names.fixed(fit.correlation[i, j], ("dec", 2))))
    return {
        "id": fit.name, "anchor": f"fit-{slug(fit.name)}", "form": fit.form,
        "responses": ", ".join(fit.responses), "range": rng,
        "cost": names.fixed(fit.cost, ("sig", 3)), "rating": fit.rating,
        "converged": fit.converged, "message": sentence(mend(fit.message)),
        "n_starts": fit.n_starts, "n_best_basin": fit.n_best_basin,
        "ill_posed": fit.ill_posed,
        "warnings": [sentence(mend(_named(fit, w))) for w in fit.warnings],
        "per_response": [{"response": r.response, "cost": names.fixed(r.cost, ("sig", 3))}
                         for r in fit.per_response],
        "params": rows,
        # a table too long or too wordy for half the page (a simultaneous fit, values fixed
        # from references) takes the page's width, its checks below it
        "wide": len(rows) > 8 or any(r["status"].startswith("fixed from") for r in rows),
        "stderr_note": STDERR_NOTES.get(fit.stderr_basis, ""),
        "table": tables.next(f"Parameters of {fit.name}"),
        "figure": figure,
        "muad": {True: "inside", False: "outside", None: "not checked against"}[muad],
        "checks": list(checks), "correlation": corr,
    }


def condition_text(condition: Mapping[str, object]) -> str:
    """"climb, Altitude 15000 ft, TAS 150 m/s": a data set's condition in words."""
    parts = []
    for k, v in condition.items():
        label = names.condition_label(k)
        if isinstance(v, str):
            parts.append(v if k in ("config", "configuration") else f"{label} {v}")
            continue
        name, _, units = label.partition(", ")
        value = condition_value(v)
        parts.append(f"{name} {value}" + (f" {units}" if units else ""))
    return ", ".join(parts)


def condition_value(v: object) -> str:
    """A condition value as the spec states it (``150``, ``0.78``, ``cruise``)."""
    if isinstance(v, bool) or not isinstance(v, int | float):
        return str(v)
    return f"{v:g}".replace("-", "−")


def _named(fit: FitResult, text: str) -> str:
    """``text`` with each ``<response>.<param>`` key of ``fit`` as the parameter tables
    print it ("1/T_nz1 (nzx_orig_climb)"), longest first so no key splits another."""
    for name in sorted((n for n in fit.params if "." in n), key=len, reverse=True):
        text = re.sub(rf"(?<![\w.]){re.escape(name)}(?![\w])", names.symbol(name), text)
    return text

