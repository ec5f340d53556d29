"""Stage 3, fit: the LOES fits in dependency order (fixed values may name other results)."""

from __future__ import annotations

from fqcheck import loes
from fqcheck.errors import FqcheckError
from fqcheck.pipeline.campaign import Campaign, convention
from fqcheck.spec.schema import (
    CustomForm,
)

PHUGOID_FIELDS = {"omega": "omega_ph", "omega_ph": "omega_ph", "zeta": "zeta_ph",
                  "zeta_ph": "zeta_ph"}


def _resolve_fixed(c: Campaign, fid: str) -> dict[str, float]:
    out: dict[str, float] = {}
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
        else:
            ref = c.fits[ref_id]
            if not ref.converged:
                raise c.spec.error(f"fit {ref_id!r} did not converge; its {field_name} cannot "
                                   "be fixed", key)
            out[name] = ref.params[field_name].value
    return out


def _form_of(form: str | list[str] | CustomForm, fid: str) -> str | loes.Form | list[str]:
    if isinstance(form, CustomForm):
        return loes.custom_form(fid, form.model_dump())
    return form


def fit_all(c: Campaign) -> None:
    spec = c.spec
    for i, fid in enumerate(spec.fit_order):
        c.progress("fit", fid, i, len(spec.fit_order))
        f = spec.fits[fid]
        key = f"fits.{fid}"
        try:
            c.fits[fid] = loes.fit(
                [c.responses[rid] for rid in f.response_ids], _form_of(f.form, fid),
                (f.range[0], f.range[1]), fixed=_resolve_fixed(c, fid), bounds=dict(f.bounds),
                initial=dict(f.initial), convention=convention(spec, fid),
                coherence_threshold=max(spec.coherence_threshold_for(r) for r in f.response_ids),
                name=fid, labels=list(f.response_ids))
        except FqcheckError as err:
            if err.file is not None and err.line is not None:
                raise
            raise spec.error(err.message, f"{key}.{err.key}" if err.key else key, err.hint,
                             type(err)) from err
