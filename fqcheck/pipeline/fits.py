"""Stage 3, fit: the LOES fits in dependency order (fixed values may name other results).

A fixed value may be a reference (docs/spec.md): ``phugoid.<id>.omega|zeta`` or
``fits.<id>.<param>`` (``fits.<id>.<response>.<param>`` for one response of a simultaneous
fit). The loader orders the fits so that every referenced fit runs first; the parameter
fixed from a reference keeps the reference (``ParamResult.source``) and its source's
standard error, so that a criterion on this fit sees that uncertainty.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import replace

from fqcheck import loes
from fqcheck.errors import FqcheckError
from fqcheck.pipeline.campaign import Campaign, convention
from fqcheck.spec.schema import CustomForm, Fit

PHUGOID_FIELDS = {"omega": "omega_ph", "omega_ph": "omega_ph", "zeta": "zeta_ph",
                  "zeta_ph": "zeta_ph"}


def _resolve_fixed(c: Campaign, fid: str) -> tuple[dict[str, float],
                                                 dict[str, tuple[str, float]]]:
    """The fit's fixed values, references resolved; and for each reference (the reference,
    the standard error of the value it names)."""
    out: dict[str, float] = {}
    sources: dict[str, tuple[str, float]] = {}
    for name, v in c.spec.fits[fid].fixed.items():
        if not isinstance(v, str):
            out[name] = float(v)
            continue
        section, ref_id, field_name = v.split(".", 2)
        key = f"fits.{fid}.fixed.{name}"
        if section == "phugoid":
            attr = PHUGOID_FIELDS.get(field_name)
            if attr is None:
                raise c.spec.error(f"a phugoid result has no {field_name!r}", key,
                                   "use phugoid.<id>.omega or phugoid.<id>.zeta")
            ph = c.phugoids[ref_id]
            if not ph.converged:
                raise c.spec.error(f"phugoid {ref_id!r} did not converge ({ph.message}); its "
                                   f"{field_name} cannot be fixed", key)
            out[name] = float(getattr(ph, attr))
            sources[name] = (v, float(getattr(ph, f"{attr}_stderr")))
        else:
            ref = c.fits[ref_id]
            if not ref.converged:
                raise c.spec.error(f"fit {ref_id!r} did not converge; its {field_name} cannot "
                                   "be fixed", key)
            full = _full_name(ref.params, field_name)
            if full is None:
                raise c.spec.error(f"fit {ref_id!r} has no single parameter {field_name!r}",
                                   key, f"name the response: fits.{ref_id}.<response>."
                                   f"{field_name}")
            out[name] = ref.params[full].value
            sources[name] = (v, ref.params[full].stderr)
    return out, sources


def _with_sources(fit: loes.FitResult, sources: Mapping[str, tuple[str, float]]
                  ) -> loes.FitResult:
    """``fit`` with each parameter fixed from a reference marked with that reference and
    its source's standard error (the value was not re-estimated; the stderrs of the free
    parameters are conditional on it)."""
    if not sources:
        return fit
    params = dict(fit.params)
    for key, (ref, stderr) in sources.items():
        for n, p in fit.params.items():
            if p.fixed and (n == key or n.rsplit(".", 1)[-1] == key):
                params[n] = replace(p, stderr=stderr, source=ref)
    return replace(fit, params=params)


def _full_name(params: Mapping[str, object], name: str) -> str | None:
    """A referenced parameter's name in the result: as written (a shared parameter, or
    ``<response>.<param>``), else the one per-response parameter ``<response>.<name>``;
    None when there is none or more than one (the loader reports that case first)."""
    if name in params:
        return name
    hits = [n for n in params if n.rsplit(".", 1)[-1] == name]
    return hits[0] if len(hits) == 1 else None


def _form_of(form: str | list[str] | CustomForm, fid: str) -> str | loes.Form | list[str]:
    if isinstance(form, CustomForm):
        return loes.custom_form(fid, form.model_dump())
    return form


def fit_all(c: Campaign) -> None:
    spec = c.spec
    for fid in spec.fit_order:
        f = spec.fits[fid]
        key = f"fits.{fid}"
        fixed, sources = _resolve_fixed(c, fid)

        def run(fixed_values: Mapping[str, float], initial: Mapping[str, float],
                quick: bool = False, f: object = f, fid: str = fid) -> loes.FitResult:
            assert isinstance(f, Fit)
            return loes.fit(
                [c.responses[rid] for rid in f.response_ids], _form_of(f.form, fid),
                (f.range[0], f.range[1]), fixed=dict(fixed_values), bounds=dict(f.bounds),
                initial=dict(initial), convention=convention(spec, fid),
                coherence_threshold=max(spec.coherence_threshold_for(r) for r in f.response_ids),
                name=fid, labels=list(f.response_ids), share=tuple(f.share),
                **({"n_samples": 1, "n_polish": 1} if quick else {}))

        try:
            fit = run(fixed, dict(f.initial))
            c.fits[fid] = _with_sources(_propagated(fit, fixed, sources, run), sources)
        except FqcheckError as err:
            if err.file is not None and err.line is not None:
                raise
            raise spec.error(err.message, f"{key}.{err.key}" if err.key else key, err.hint,
                             type(err)) from err


Refit = Callable[..., loes.FitResult]


def _propagated(fit: loes.FitResult, fixed: Mapping[str, float],
                sources: Mapping[str, tuple[str, float]], refit: Refit) -> loes.FitResult:
    """``fit`` whose free parameters' standard errors include the uncertainty of the values
    fixed from references.

    The fit is conditional on each fixed value f; with sigma_f its source's standard error,
    the first-order change of a free parameter p is dp = p(f + sigma_f) - p(f), found by
    refitting from the solution with f moved by sigma_f (one refit per reference), and
    stderr_p^2 = stderr_p,conditional^2 + sum_f dp^2 (sources taken as independent). The
    correlation matrix stays conditional."""
    moved = {k: s for k, (_, s) in sources.items() if math.isfinite(s) and s > 0}
    if not moved or not fit.converged:
        return fit
    start = {n: p.value for n, p in fit.params.items() if not p.fixed}
    extra = dict.fromkeys(start, 0.0)
    for k, sigma in moved.items():
        other = refit({**fixed, k: fixed[k] + sigma}, start, quick=True)
        if not other.converged:
            continue
        for n in start:
            extra[n] += (other.params[n].value - start[n]) ** 2
    params = dict(fit.params)
    for n, v in extra.items():
        p = params[n]
        params[n] = replace(p, stderr=math.sqrt(p.stderr**2 + v))
    note = ("standard errors include the uncertainty of the values fixed from "
            + ", ".join(sources[k][0] for k in moved) + " (each refitted at +1 sigma)")
    return replace(fit, params=params, warnings=(*fit.warnings, note))
