"""fit_report(result) -> str: an lmfit-style text summary of a FitResult."""

from __future__ import annotations

import numpy as np

from fqcheck.loes.result import FitResult


def _fmt(v: float) -> str:
    return f"{v:.6g}" if np.isfinite(v) else "-"


def fit_report(result: FitResult, min_correl: float = 0.5) -> str:
    """Text summary: fit statistics, parameters (flags fixed and at-bound values),
    per-response cost, correlations above ``min_correl``, warnings."""
    r = result
    lines = [
        f"[[LOES fit {r.name or '(unnamed)'}]]",
        f"    form            = {r.form}",
        f"    responses       = {', '.join(r.responses)}",
        f"    fit range       = {r.range[0]:g} - {r.range[1]:g} rad/s",
        f"    convention      = {r.convention.describe()}",
        f"    cost            = {_fmt(r.cost)}  ({r.rating})",
        f"    converged       = {r.converged}  ({r.message})",
        f"    starts polished = {r.n_starts}, in the best basin: {r.n_best_basin}"
        + ("  ** ILL-POSED **" if r.ill_posed else ""),
        "[[Variables]]",
    ]
    width = max((len(n) for n in r.params), default=4)
    for n, p in r.params.items():
        unit = f" {p.units}" if p.units else ""
        if p.fixed:
            lines.append(f"    {n:<{width}} = {_fmt(p.value)}{unit} (fixed)")
            continue
        se = ""
        if np.isfinite(p.stderr):
            rel = abs(p.stderr / p.value) * 100 if p.value else np.inf
            se = f" +/- {p.stderr:.4g} ({rel:.2f}%)" if np.isfinite(rel) else f" +/- {p.stderr:.4g}"
        flag = "  (at bound)" if p.at_bound else ""
        lines.append(f"    {n:<{width}} = {_fmt(p.value)}{unit}{se}"
                     f"  [{p.min:g}, {p.max:g}]{flag}")
    if len(r.per_response) > 1:
        lines.append("[[Cost per response]]")
        lines += [f"    {rf.response:<{width}} = {_fmt(rf.cost)}" for rf in r.per_response]
    pairs = []
    names = r.correlation_names
    for a in range(len(names)):
        for b in range(a + 1, len(names)):
            rho = r.correlation[a, b]
            if np.isfinite(rho) and abs(rho) >= min_correl:
                pairs.append((abs(rho), f"    C({names[a]}, {names[b]}) = {rho:+.4f}"))
    if pairs:
        lines.append(f"[[Correlations]] (unreported correlations are < {min_correl:.3f})")
        lines += [s for _, s in sorted(pairs, reverse=True)]
    if r.warnings:
        lines.append("[[Warnings]]")
        lines += [f"    - {w}" for w in r.warnings]
    return "\n".join(lines)
