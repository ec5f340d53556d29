"""Cross-reference checks after the schema: every id that is named exists.

Each check raises one SpecError at the key that holds the bad reference, with
a did-you-mean hint.  ``Where`` is the small locator the loader hands in.
"""

from __future__ import annotations

import difflib
import os
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path

from fqcheck.errors import SpecError
from fqcheck.spec.schema import (
    CustomForm,
    FileDataset,
    ModelDataset,
    SimulateDataset,
    SpecDocument,
)
from fqcheck.spec.schema.settings import check_grid

Where = Callable[[str, str, str | None], SpecError]  # (key, message, hint) -> located error
# phugoid.<id>.<param>, fits.<id>.<param>, or fits.<id>.<response>.<param> (a parameter of
# one response of a simultaneous fit, when the bare name would be ambiguous)
REF_RE = re.compile(r"^(phugoid|fits)\.([A-Za-z_][A-Za-z0-9_\-]*)\."
                    r"((?:[A-Za-z_][A-Za-z0-9_\-]*\.)?[^.\s]+)$")
EXTENSIONS = {".csv": "csv", ".mat": "mat", ".h5": "hdf5", ".hdf5": "hdf5", ".he5": "hdf5",
              ".parquet": "parquet", ".pq": "parquet"}


def did_you_mean(name: str, valid: Iterable[str]) -> str | None:
    valid = list(valid)
    close = difflib.get_close_matches(name, valid, n=1, cutoff=0.6)
    if close:
        return f"did you mean {close[0]!r}?"
    if valid:
        shown = ", ".join(sorted(valid)[:12]) + (", ..." if len(valid) > 12 else "")
        return f"known: {shown}"
    return None


def channel_names(doc: SpecDocument, dataset_id: str) -> tuple[str, ...]:
    """Channels a dataset provides: declared ones, or the simulation's input and output."""
    ds = doc.datasets[dataset_id]
    if isinstance(ds, FileDataset):
        return tuple(ds.channels)
    if isinstance(ds, SimulateDataset):
        return (ds.simulate.input.channel, ds.simulate.output)
    return ()


def campaign_root(spec_path: Path) -> Path:
    """The campaign tree: the parent of the spec file's directory, every symbolic link
    resolved (where the directory really is)."""
    return Path(os.path.realpath(spec_path.absolute().parent / os.pardir))


def resolve_data_path(spec_path: Path, file: str) -> Path:
    """``file`` relative to the spec file's directory, with every symbolic link resolved
    (``..`` after a link goes where the file system goes): where the bytes live."""
    p = Path(os.path.expanduser(file))
    if not p.is_absolute():
        p = spec_path.absolute().parent / p
    return Path(os.path.realpath(p))


def _lexical(spec_path: Path, file: str) -> Path:
    p = Path(os.path.expanduser(file))
    return Path(os.path.normpath(p if p.is_absolute() else spec_path.absolute().parent / p))


def data_format(ds: FileDataset) -> str | None:
    return ds.format or EXTENSIONS.get(Path(ds.file).suffix.lower())


def _ref(kind: str, name: str, valid: Mapping[str, object], key: str, where: Where) -> None:
    if name not in valid:
        raise where(key, f"no {kind} {name!r}", did_you_mean(name, valid))


def _form_params(form: object, known_forms: Mapping[str, Sequence[str]]) -> set[str]:
    if isinstance(form, CustomForm):
        return set(form.param_names)
    names = [form] if isinstance(form, str) else list(form)  # type: ignore[call-overload]
    out: set[str] = set()
    for n in names:
        out |= set(known_forms.get(n, ()))
    return out


def check(
    doc: SpecDocument,
    spec_path: Path,
    where: Where,
    *,
    known_forms: Mapping[str, Sequence[str]] | None = None,
    known_criteria: Sequence[str] | None = None,
    check_files: bool = True,
    known_denominators: Mapping[str, Sequence[str]] | None = None,
) -> None:
    """Raise the first cross-reference error found, in document order.

    ``known_denominators`` ({form name: its denominator parameters}) lets a reference to a
    simultaneous fit be checked for ambiguity (see ``_check_fit_param``)."""
    root = campaign_root(spec_path)
    for did, ds in doc.datasets.items():
        key = f"datasets.{did}"
        if isinstance(ds, FileDataset):
            path = resolve_data_path(spec_path, ds.file)
            if not doc.allow_outside_paths and os.path.commonpath([root, path]) != str(root):
                via = "" if path == _lexical(spec_path, ds.file) else f" (a link to {path})"
                raise where(f"{key}.file", f"data file {ds.file!r}{via} is outside the "
                            f"campaign directory {root}", "move the data under the campaign "
                            "directory or set 'allow_outside_paths: true'")
            if data_format(ds) is None:
                raise where(f"{key}.file", f"cannot tell the format of {ds.file!r} from its "
                            "extension", "add 'format: csv|mat|hdf5|parquet'")
            if check_files:
                try:
                    is_file, is_dir = path.is_file(), path.is_dir()
                except OSError as exc:  # a name longer than the file system allows ...
                    raise where(f"{key}.file", f"cannot use data file {ds.file!r}: "
                                f"{exc.strerror or exc}", None) from None
                if not is_file:
                    what = ("is a directory" if is_dir else "is not a regular file (a pipe or "
                            "a device?)" if path.exists() else "does not exist")
                    raise where(f"{key}.file", f"data file {ds.file!r} {what} ({path})", None)
            _check_own_times(ds, key, where)
        elif isinstance(ds, SimulateDataset):
            src = ds.simulate.input
            _ref("dataset", src.dataset, doc.datasets, f"{key}.simulate.input.dataset", where)
            if not isinstance(doc.datasets[src.dataset], FileDataset):
                raise where(f"{key}.simulate.input.dataset", f"dataset {src.dataset!r} is not "
                            "measured time histories (a 'file' dataset)", None)
            chans = channel_names(doc, src.dataset)
            if src.channel not in chans:
                raise where(f"{key}.simulate.input.channel", f"dataset {src.dataset!r} has no "
                            f"channel {src.channel!r}", did_you_mean(src.channel, chans))

    for rid, r in doc.responses.items():
        key = f"responses.{rid}"
        _ref("dataset", r.dataset, doc.datasets, f"{key}.dataset", where)
        if r.omega is not None:
            grid = doc.settings.omega.model_dump() | {
                k: getattr(r.omega, k) for k in r.omega.model_fields_set}
            try:
                check_grid(grid["min"], grid["max"], grid["points_per_decade"])
            except ValueError as exc:
                raise where(f"{key}.omega", f"the grid {exc} (keys not given come from "
                            "settings.omega)", None) from None
        ds = doc.datasets[r.dataset]
        if isinstance(ds, ModelDataset):
            for k in ("input", "output", "windows", "overlap", "coherence_threshold",
                      "conditioned_on", "filter_removed"):
                if k in r.model_fields_set:
                    raise where(f"{key}.{k}", f"dataset {r.dataset!r} is an analytic model: "
                                f"its response takes no {k!r}", f"remove '{k}'")
            continue
        chans = channel_names(doc, r.dataset)
        for k in ("input", "output"):
            name = getattr(r, k)
            if name is None:
                raise where(f"{key}.{k}", f"required key {k!r} is missing (a response of time "
                            "histories names its input and output channels)",
                            f"channels of {r.dataset!r}: {', '.join(chans)}")
            if name not in chans:
                raise where(f"{key}.{k}", f"dataset {r.dataset!r} has no channel {name!r}",
                            did_you_mean(name, chans))
        if r.input == r.output:
            raise where(f"{key}.output", f"input and output are the same channel {r.input!r}",
                        None)
        if r.conditioned_on is not None:
            k = f"{key}.conditioned_on"
            if r.conditioned_on not in chans:
                raise where(k, f"dataset {r.dataset!r} has no channel {r.conditioned_on!r}",
                            did_you_mean(r.conditioned_on, chans))
            if r.conditioned_on in (r.input, r.output):
                raise where(k, f"conditioned_on {r.conditioned_on!r} must be a second input, "
                            "not the response's input or output", None)

    for pid, ph in doc.phugoid.items():
        key = f"phugoid.{pid}"
        _ref("dataset", ph.dataset, doc.datasets, f"{key}.dataset", where)
        chans = channel_names(doc, ph.dataset)
        if isinstance(doc.datasets[ph.dataset], ModelDataset):
            raise where(f"{key}.dataset", f"dataset {ph.dataset!r} is an analytic model; a "
                        "phugoid needs time histories", None)
        if ph.channel not in chans:
            raise where(f"{key}.channel", f"dataset {ph.dataset!r} has no channel "
                        f"{ph.channel!r}", did_you_mean(ph.channel, chans))

    _check_fits(doc, where, known_forms, known_denominators)

    seen: dict[str, int] = {}
    for i, c in enumerate(doc.checks):
        key = f"checks[{i}]"
        if c.fit is not None:
            _ref("fit", c.fit, doc.fits, f"{key}.fit", where)
        else:
            _ref("response", str(c.response), doc.responses, f"{key}.response", where)
        if known_criteria is not None and c.criterion not in known_criteria:
            raise where(f"{key}.criterion", f"unknown criterion {c.criterion!r}",
                        did_you_mean(c.criterion, known_criteria))
        if c.id in seen:
            raise where(f"{key}.id" if "id" in c.model_fields_set else key,
                        f"check id {c.id!r} is used twice (also checks[{seen[c.id]}])",
                        "give one of them an explicit, distinct 'id'")
        seen[c.id] = i

    seen = {}
    subjects = set(doc.fits) | set(doc.responses)
    for i, cmp in enumerate(doc.comparisons):
        key = f"comparisons[{i}]"
        for k in ("baseline", "candidate"):
            name = getattr(cmp, k)
            if name not in subjects:
                raise where(f"{key}.{k}", f"no fit or response {name!r}",
                            did_you_mean(name, subjects))
        for j, f in enumerate(cmp.spread or ()):
            _ref("fit", f, doc.fits, f"{key}.spread[{j}]", where)
        if cmp.id in seen:
            raise where(f"{key}.id" if "id" in cmp.model_fields_set else key,
                        f"comparison id {cmp.id!r} is used twice "
                        f"(also comparisons[{seen[cmp.id]}])",
                        "give one of them an explicit, distinct 'id'")
        seen[cmp.id] = i

    _check_timing(doc, where)


def _check_timing(doc: SpecDocument, where: Where) -> None:
    """Timing checks name a dataset with time histories, two different channels of it,
    and distinct ids."""
    seen: dict[str, int] = {}
    for i, tc in enumerate(doc.timing_checks):
        key = f"timing_checks[{i}]"
        _ref("dataset", tc.dataset, doc.datasets, f"{key}.dataset", where)
        if isinstance(doc.datasets[tc.dataset], ModelDataset):
            raise where(f"{key}.dataset", f"dataset {tc.dataset!r} is an analytic model; a "
                        "timing check needs time histories", None)
        chans = channel_names(doc, tc.dataset)
        for k in ("input", "output"):
            name = getattr(tc, k)
            if name not in chans:
                raise where(f"{key}.{k}", f"dataset {tc.dataset!r} has no channel {name!r}",
                            did_you_mean(name, chans))
        if tc.input == tc.output:
            raise where(f"{key}.output", f"input and output are the same channel {tc.input!r}",
                        None)
        if tc.id in seen:
            raise where(f"{key}.id" if "id" in tc.model_fields_set else key,
                        f"timing check id {tc.id!r} is used twice "
                        f"(also timing_checks[{seen[tc.id]}])",
                        "give one of them an explicit, distinct 'id'")
        seen[tc.id] = i


def _check_own_times(ds: FileDataset, key: str, where: Where) -> None:
    """Channels with their own ``time`` column: not the column itself, and at least one
    channel on the dataset's time base."""
    own = [n for n, c in ds.channels.items() if c.time is not None]
    for n in own:
        c = ds.channels[n]
        if c.time == c.column:
            raise where(f"{key}.channels.{n}.time", f"channel {n!r} names its own column "
                        f"{c.column!r} as its time", None)
    if own and len(own) == len(ds.channels):
        raise where(f"{key}.channels.{own[0]}.time", "every channel has its own time column; "
                    "at least one must be on the dataset's time base (the one others are "
                    "resampled onto)", None)


def _check_fits(doc: SpecDocument, where: Where,
                known_forms: Mapping[str, Sequence[str]] | None,
                known_denominators: Mapping[str, Sequence[str]] | None = None) -> None:
    deps: dict[str, list[tuple[str, str]]] = {}  # fit -> [(fit it needs, key)]
    for fid, fit in doc.fits.items():
        key = f"fits.{fid}"
        if fit.response is not None:
            _ref("response", fit.response, doc.responses, f"{key}.response", where)
        for j, r in enumerate(fit.responses or ()):
            _ref("response", r, doc.responses, f"{key}.responses[{j}]", where)
        params: set[str] | None = None
        if known_forms is not None:
            names = [fit.form] if isinstance(fit.form, str) else (
                fit.form if isinstance(fit.form, list) else [])
            for j, n in enumerate(names):
                if n not in known_forms:
                    k = f"{key}.form" if isinstance(fit.form, str) else f"{key}.form[{j}]"
                    raise where(k, f"unknown LOES form {n!r}", did_you_mean(n, known_forms))
            params = _form_params(fit.form, known_forms)
        elif isinstance(fit.form, CustomForm):
            params = set(fit.form.param_names)
        if params is not None:
            for section in ("fixed", "initial", "bounds"):
                for p in getattr(fit, section):
                    if p not in params:
                        raise where(f"{key}.{section}.{p}", f"the form of fit {fid!r} has no "
                                    f"parameter {p!r}", did_you_mean(p, params))
        if known_forms is not None:
            per = _per_response_forms(fit.form, len(fit.response_ids), known_forms)
            for j, p in enumerate(fit.share):
                lacking = [r for r, ps in zip(fit.response_ids, per, strict=False)
                           if p not in ps]
                if lacking:
                    raise where(f"{key}.share[{j}]", f"parameter {p!r} is not in the form of "
                                f"every response (not in {', '.join(lacking)})",
                                did_you_mean(p, set.intersection(*per)))
        deps[fid] = []
        for p, v in fit.fixed.items():
            if not isinstance(v, str):
                continue
            k = f"{key}.fixed.{p}"
            m = REF_RE.match(v)
            if m is None:
                raise where(k, f"fixed value {v!r} is neither a number nor a reference",
                            "a reference reads 'phugoid.<id>.<param>' or 'fits.<id>.<param>'")
            section, ref_id, ref_param = m.groups()
            if section == "phugoid":
                _ref("phugoid identification", ref_id, doc.phugoid, k, where)
                continue
            _ref("fit", ref_id, doc.fits, k, where)
            if ref_id == fid:
                raise where(k, f"fit {fid!r} fixes {p!r} from its own result {v!r}", None)
            if known_forms is not None:
                _check_fit_param(doc, ref_id, ref_param, known_forms, known_denominators, k,
                                 where)
            deps[fid].append((ref_id, k))
    order(deps, where)


def _per_response_forms(form: object, n: int,
                         known_forms: Mapping[str, Sequence[str]]) -> list[set[str]]:
    if isinstance(form, CustomForm):
        return [set(form.param_names)] * n
    names = [form] * n if isinstance(form, str) else list(form)  # type: ignore[call-overload]
    return [set(known_forms.get(f, ())) for f in names]


def _shared_params(form: object, known_denominators: Mapping[str, Sequence[str]]) -> set[str]:
    """The denominator parameters: shared by every response of a simultaneous fit."""
    if isinstance(form, CustomForm):
        d = form.denominator
        return set(d.real) | {p for q in d.quadratic for p in q}
    names = [form] if isinstance(form, str) else list(form)  # type: ignore[call-overload]
    return set(known_denominators.get(str(names[0]), ())) if names else set()


def _check_fit_param(doc: SpecDocument, ref_id: str, ref_param: str,
                     known_forms: Mapping[str, Sequence[str]],
                     known_denominators: Mapping[str, Sequence[str]] | None,
                     key: str, where: Where) -> None:
    """A fit's parameter named by a reference exists and is unambiguous.

    In a simultaneous fit every response has its own gain, numerator and delay
    (``<response>.<name>``) and they share the denominator: a bare name must be a
    denominator parameter or belong to one response only; otherwise the reference
    names the response, ``fits.<id>.<response>.<param>``."""
    fit = doc.fits[ref_id]
    rids = list(fit.response_ids)
    per = _per_response_forms(fit.form, len(rids), known_forms)
    if "." in ref_param:
        rid, name = ref_param.split(".", 1)
        if rid not in rids:
            raise where(key, f"fit {ref_id!r} fits no response {rid!r}", did_you_mean(rid, rids))
        params = per[rids.index(rid)] if len(per) == len(rids) else set()
        if name not in params:
            raise where(key, f"the form of response {rid!r} in fit {ref_id!r} has no parameter "
                        f"{name!r}", did_you_mean(name, params))
        return
    union: set[str] = set().union(*per)
    if ref_param not in union:
        raise where(key, f"the form of fit {ref_id!r} has no parameter {ref_param!r}",
                    did_you_mean(ref_param, union))
    if len(rids) < 2 or known_denominators is None:
        return
    holders = [r for r, ps in zip(rids, per, strict=False) if ref_param in ps]
    shared = _shared_params(fit.form, known_denominators) | set(fit.share)
    if len(holders) > 1 and ref_param not in shared:
        raise where(key, f"fit {ref_id!r} has a parameter {ref_param!r} for each of its "
                    f"responses ({', '.join(holders)})",
                    f"name one: 'fits.{ref_id}.{holders[0]}.{ref_param}'")


def order(deps: Mapping[str, Sequence[tuple[str, str]]], where: Where) -> list[str]:
    """Topological order of the fits (a fit after every fit it takes a fixed value from);
    a cycle is a SpecError at the reference that closes it."""
    done: list[str] = []
    state: dict[str, int] = {}  # 1 visiting, 2 done

    def visit(f: str, trail: list[str]) -> None:
        state[f] = 1
        for g, key in deps.get(f, ()):
            if state.get(g) == 1:
                cycle = [*trail[trail.index(g):], f, g] if g in trail else [f, g]
                raise where(key, "circular reference between fits: " + " -> ".join(cycle),
                            "fix one of these values to a number")
            if state.get(g) is None:
                visit(g, [*trail, f])
        state[f] = 2
        done.append(f)

    for f in deps:
        if state.get(f) is None:
            visit(f, [])
    return done
