"""Stage 3, fit: the LOES fits in dependency order (fixed values may name other results).

A fixed value may be a reference (docs/spec.md): ``phugoid.<id>.omega|zeta`` or
``fits.<id>.<param>`` (``fits.<id>.<response>.<param>`` for one response of a simultaneous
fit). The loader orders the fits so that every referenced fit runs first; the parameter
fixed from a reference keeps the reference (``ParamResult.source``) and its source's
standard error, so that a criterion on this fit sees that uncertainty.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import replace

from fqcheck import freqresp, loes
from fqcheck.errors import FqcheckError
from fqcheck.loes.phugoid import PhugoidResult
from fqcheck.pipeline.cache import NO_CACHE, StageCache, array_digest
from fqcheck.pipeline.campaign import convention, frozen, tell
from fqcheck.pipeline.workers import Item, Workers
from fqcheck.spec import Spec
from fqcheck.spec.schema import CustomForm

PHUGOID_FIELDS = {"omega": "omega_ph", "omega_ph": "omega_ph", "zeta": "zeta_ph",
                  "zeta_ph": "zeta_ph"}


def resolve_fixed(spec: Spec, fid: str, phugoids: Mapping[str, PhugoidResult],
                  fits: Mapping[str, loes.FitResult]
                  ) -> tuple[dict[str, float], dict[str, tuple[str, float]]]:
    """The fixed values of fit ``fid`` as numbers, references to a phugoid result or to
    a parameter of an earlier fit resolved; and for each reference (the reference,
    the standard error of the value it names)."""
    out: dict[str, float] = {}
    sources: dict[str, tuple[str, float]] = {}
    for name, v in spec.fits[fid].fixed.items():
        if not isinstance(v, str):
            out[name] = float(v)
            continue
        section, ref_id, field_name = v.split(".", 2)
        key = f"fits.{fid}.fixed.{name}"
        if section == "phugoid":
            attr = PHUGOID_FIELDS.get(field_name)
            if attr is None:
                raise spec.error(f"a phugoid result has no {field_name!r}", key,
                                   "use phugoid.<id>.omega or phugoid.<id>.zeta")
            ph = phugoids[ref_id]
            if not ph.converged:
                raise spec.error(f"phugoid {ref_id!r} did not converge ({ph.message}); its "
                                   f"{field_name} cannot be fixed", key)
            out[name] = float(getattr(ph, attr))
            sources[name] = (v, float(getattr(ph, f"{attr}_stderr")))
        else:
            ref = fits[ref_id]
            if not ref.converged:
                raise spec.error(f"fit {ref_id!r} did not converge; its {field_name} cannot "
                                   "be fixed", key)
            full = _full_name(ref.params, field_name)
            if full is None:
                raise spec.error(f"fit {ref_id!r} has no single parameter {field_name!r}",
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


def fit(spec: Spec, responses: Mapping[str, freqresp.FrequencyResponse],
        phugoids: Mapping[str, PhugoidResult], cache: StageCache = NO_CACHE
        ) -> Mapping[str, loes.FitResult]:
    """Every fit, in dependency order (a fixed value may name an earlier fit's result).

    The fits run in worker processes (``workers``), each as soon as the fits it references
    have finished; their results are taken in dependency order, so an error (a reference
    that cannot be resolved, a fit that raises) is the one a serial run raises."""
    order = list(spec.fit_order)
    out: dict[str, loes.FitResult] = {}
    started: dict[str, Item[loes.FitResult]] = {}
    refused: dict[str, FqcheckError] = {}

    def one(fid: str, fixed: Mapping[str, float],
            sources: Mapping[str, tuple[str, float]]) -> loes.FitResult:
        return fit_one(spec, fid, responses, fixed, cache, sources)

    with Workers(one, len(order), cache) as pool:
        for i, fid in enumerate(order):
            for ready in order[i:]:
                if (ready in started or ready in refused
                        or not references(spec, ready) <= out.keys()):
                    continue
                try:
                    fixed, sources = resolve_fixed(spec, ready, phugoids, out)
                except FqcheckError as err:
                    refused[ready] = err
                    continue
                started[ready] = pool.submit(ready, fixed, sources)
            if fid in refused:
                raise refused[fid]
            tell("fit", fid, i, len(order))
            out[fid] = _with_phugoid_notes(spec, fid, phugoids, started[fid].result())
    return frozen(out)


def _with_phugoid_notes(spec: Spec, fid: str, phugoids: Mapping[str, PhugoidResult],
                        fit: loes.FitResult) -> loes.FitResult:
    """``fit`` with a warning for each phugoid it fixes values from whose standard errors
    are a cautious reading (``PhugoidResult.errors_settled``)."""
    notes = []
    for ref in sorted(references(spec, fid, "phugoid")):
        ph = phugoids.get(ref)
        if ph is not None and not ph.errors_settled:
            notes.append(f"phugoid {ref}: the record's noise could not be told apart from "
                         "the phugoid and the trend, so the standard errors of its omega and "
                         "zeta (and what they add here) are a cautious reading, not a settled "
                         "one")
    return replace(fit, warnings=(*fit.warnings, *notes)) if notes else fit


def references(spec: Spec, fid: str, section: str = "fits") -> set[str]:
    """The ids of the ``section`` ("fits" or "phugoid") whose results fit ``fid`` fixes
    values from."""
    return {v.split(".", 2)[1] for v in spec.fits[fid].fixed.values()
            if isinstance(v, str) and v.startswith(f"{section}.")}


def fit_one(spec: Spec, fid: str, responses: Mapping[str, freqresp.FrequencyResponse],
            fixed: Mapping[str, float], cache: StageCache = NO_CACHE,
            sources: Mapping[str, tuple[str, float]] | None = None) -> loes.FitResult:
    """Fit ``fid`` to its responses with its fixed values already resolved to numbers
    (``sources``: for a value fixed from a reference, the reference and its standard
    error, propagated into the free parameters' errors); cached by the fit's keys, those
    numbers, the sources and the responses' arrays."""
    f = spec.fits[fid]
    key = f"fits.{fid}"
    frs = [responses[rid] for rid in f.response_ids]
    conv = convention(spec, fid)
    threshold = max(spec.coherence_threshold_for(r) for r in f.response_ids)
    sources = dict(sources or {})

    def run(fixed_values: Mapping[str, float], initial: Mapping[str, float],
            quick: bool = False) -> loes.FitResult:
        return loes.fit(
            frs, _form_of(f.form, fid), (f.range[0], f.range[1]), fixed=dict(fixed_values),
            bounds=dict(f.bounds), initial=dict(initial), convention=conv,
            coherence_threshold=threshold, name=fid, labels=list(f.response_ids),
            share=tuple(f.share), **({"n_samples": 0, "n_polish": 1} if quick else {}))

    parts = {"id": fid, "fit": f.model_dump(mode="json"), "fixed": dict(fixed),
             "sources": {k: [r, s] for k, (r, s) in sorted(sources.items())},
             "convention": dataclasses.asdict(conv), "coherence_threshold": threshold,
             "responses": [[fr.name, array_digest(fr.omega, fr.H, fr.coherence,
                                                  fr.random_error)] for fr in frs]}
    try:
        return cache.get_or_compute("fit", parts, lambda: _with_sources(_propagated(
            run(fixed, dict(f.initial)), fixed, sources, run), sources),
            keep=lambda fit: fit.converged)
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
    refitting from the solution with f moved by sigma_f (one refit per reference, polished
    from the solution alone: a global search there would only find the same basin), and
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
