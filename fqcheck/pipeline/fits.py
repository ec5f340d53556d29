"""Stage 3, fit: the LOES fits in dependency order (fixed values may name other results)."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

from fqcheck import freqresp, loes
from fqcheck.errors import FqcheckError
from fqcheck.loes.phugoid import PhugoidResult
from fqcheck.pipeline.cache import NO_CACHE, StageCache, array_digest
from fqcheck.pipeline.campaign import convention, frozen, tell
from fqcheck.spec import Spec
from fqcheck.spec.schema import (
    CustomForm,
)

PHUGOID_FIELDS = {"omega": "omega_ph", "omega_ph": "omega_ph", "zeta": "zeta_ph",
                  "zeta_ph": "zeta_ph"}


def resolve_fixed(spec: Spec, fid: str, phugoids: Mapping[str, PhugoidResult],
                  fits: Mapping[str, loes.FitResult]) -> dict[str, float]:
    """The fixed values of fit ``fid`` as numbers: references to a phugoid result or to a
    parameter of an earlier fit replaced by their values."""
    out: dict[str, float] = {}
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
        else:
            ref = fits[ref_id]
            if not ref.converged:
                raise spec.error(f"fit {ref_id!r} did not converge; its {field_name} cannot "
                                 "be fixed", key)
            out[name] = ref.params[field_name].value
    return out


def _form_of(form: str | list[str] | CustomForm, fid: str) -> str | loes.Form | list[str]:
    if isinstance(form, CustomForm):
        return loes.custom_form(fid, form.model_dump())
    return form


def fit(spec: Spec, responses: Mapping[str, freqresp.FrequencyResponse],
        phugoids: Mapping[str, PhugoidResult], cache: StageCache = NO_CACHE
        ) -> Mapping[str, loes.FitResult]:
    """Every fit, in dependency order (a fixed value may name an earlier fit's result)."""
    out: dict[str, loes.FitResult] = {}
    for i, fid in enumerate(spec.fit_order):
        tell("fit", fid, i, len(spec.fit_order))
        out[fid] = fit_one(spec, fid, responses, resolve_fixed(spec, fid, phugoids, out), cache)
    return frozen(out)


def fit_one(spec: Spec, fid: str, responses: Mapping[str, freqresp.FrequencyResponse],
            fixed: Mapping[str, float], cache: StageCache = NO_CACHE) -> loes.FitResult:
    """Fit ``fid`` to its responses with its fixed values already resolved to numbers;
    cached by the fit's keys, those numbers and the responses' arrays."""
    f = spec.fits[fid]
    key = f"fits.{fid}"
    frs = [responses[rid] for rid in f.response_ids]
    conv = convention(spec, fid)
    threshold = max(spec.coherence_threshold_for(r) for r in f.response_ids)
    parts = {"id": fid, "fit": f.model_dump(mode="json"), "fixed": dict(fixed),
             "convention": dataclasses.asdict(conv), "coherence_threshold": threshold,
             "responses": [[fr.name, array_digest(fr.omega, fr.H, fr.coherence,
                                                  fr.random_error)] for fr in frs]}
    try:
        return cache.get_or_compute("fit", parts, lambda: loes.fit(
            frs, _form_of(f.form, fid), (f.range[0], f.range[1]), fixed=dict(fixed),
            bounds=dict(f.bounds), initial=dict(f.initial), convention=conv,
            coherence_threshold=threshold, name=fid, labels=list(f.response_ids)),
            keep=lambda fit: fit.converged)
    except FqcheckError as err:
        if err.file is not None and err.line is not None:
            raise
        raise spec.error(err.message, f"{key}.{err.key}" if err.key else key, err.hint,
                         type(err)) from err
