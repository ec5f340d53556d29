"""load_spec: YAML file -> validated, immutable Spec that remembers its lines.

Every error is one SpecError naming the spec file, the line and the dotted key
(``datasets.orig_cruise.channels.q.column``; list items as ``checks[2]``), on
one line, with a hint where one helps.
"""

from __future__ import annotations

import hashlib
import re
import types
import typing
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel, PrivateAttr, ValidationError

from fqcheck.data import units as units_
from fqcheck.data.readers import load_time_history, open_table
from fqcheck.data.timehistory import TimeHistory
from fqcheck.errors import DataError, FqcheckError, SpecError
from fqcheck.spec import crossref, unitcheck
from fqcheck.spec.expand import expand, origin_of
from fqcheck.spec.schema import (
    UNION_TAGS,
    CostSettings,
    FileDataset,
    OmegaGrid,
    SpecDocument,
)
from fqcheck.spec.yamlload import KeyPath, dotted, load_yaml, parse_dotted

MAX_SPEC_BYTES = 10_000_000


class Spec(SpecDocument):
    """A validated campaign spec (frozen) plus where it came from.

    ``path`` is the spec file (absolute), ``text`` its decoded content, ``sha256``
    the hex digest of its bytes.  ``line_of('fits.a.range')`` gives the 1-based
    line of a key (None if the key is not in the file, e.g. a default).
    """

    _path: Path = PrivateAttr(default=Path())
    _display: str = PrivateAttr(default="")  # how errors name the spec (its path as given)
    _text: str = PrivateAttr(default="")
    _sha256: str = PrivateAttr(default="")
    _lines: Mapping[KeyPath, int] = PrivateAttr(default_factory=dict)
    _fit_order: tuple[str, ...] = PrivateAttr(default=())
    _origins: Mapping[KeyPath, str] = PrivateAttr(default_factory=dict)

    @property
    def path(self) -> Path:
        return self._path

    @property
    def text(self) -> str:
        return self._text

    @property
    def sha256(self) -> str:
        return self._sha256

    def line_of(self, key_path: str) -> int | None:
        """Line of a dotted key (``a.b[2].c``; ``a.b.2.c`` also works), or None."""
        path = self._lookup(key_path)
        return self._lines.get(path) if path is not None else None

    def nearest_line(self, key_path: str) -> int | None:
        """Line of the key or of its nearest ancestor that is in the file."""
        return _nearest(self._lines, _to_path(key_path, self._lines))

    def _lookup(self, key_path: str) -> KeyPath | None:
        path = _to_path(key_path, self._lines)
        return path if path in self._lines else None

    def error(self, message: str, key: str, hint: str | None = None,
              cls: type[FqcheckError] = SpecError) -> FqcheckError:
        """An error located at ``key`` of this spec (for problems found later by the pipeline)."""
        return cls(_one_line(message) + _from(self._origins, _to_path(key, self._lines)),
                   file=self._display or self._path, line=self.nearest_line(key), key=key,
                   hint=_one_line(hint) if hint else None)

    def locate(self, err: FqcheckError, dataset: str) -> FqcheckError:
        """Re-locate an error raised while reading ``dataset``'s data file into the spec.

        The result has the spec file, the line of ``datasets.<id>.<err.key>`` and that
        dotted key; the message ends with the data file as the spec writes it.
        """
        ds = self.datasets.get(dataset)
        data_file = ds.file if isinstance(ds, FileDataset) else (err.file or "")
        key = f"datasets.{dataset}" + (f".{err.key}" if err.key else "")
        message = (err.message + (f" in data file {data_file}" if data_file else "")
                   + _from(self._origins, _to_path(key, self._lines)))
        new = type(err)(message, file=self._display or self._path,
                        line=self.nearest_line(key), key=key, hint=err.hint)
        new.__cause__ = err
        return new

    def data_path(self, dataset: str) -> Path:
        """Absolute, normalised path of a file dataset's data file."""
        ds = self.datasets[dataset]
        if not isinstance(ds, FileDataset):
            raise KeyError(f"dataset {dataset!r} has no data file")
        return crossref.resolve_data_path(self._path, ds.file)

    def data_format(self, dataset: str) -> str:
        """csv | mat | hdf5 | parquet: the ``format`` key or the file extension."""
        ds = self.datasets[dataset]
        if not isinstance(ds, FileDataset):
            raise KeyError(f"dataset {dataset!r} has no data file")
        return crossref.data_format(ds) or ""

    def read_dataset(self, dataset: str) -> TimeHistory:
        """``load_time_history`` of a file dataset with its spec keys; a DataError comes
        back located in the spec (see ``locate``)."""
        ds = self.datasets[dataset]
        if not isinstance(ds, FileDataset):
            raise KeyError(f"dataset {dataset!r} has no data file")
        try:
            return load_time_history(
                self.data_path(dataset), name=dataset, time=ds.time,
                channels={n: c for n, c in ds.channels.items() if c.time is None},
                segments=ds.segments, sample_rate_hz=ds.sample_rate_hz,
                format=self.data_format(dataset), condition=ds.condition,
                allow_external=self.allow_outside_paths,
                canonical_units=self.settings.units)
        except FqcheckError as err:
            raise self.locate(err, dataset) from err

    def read_own_time_channel(self, dataset: str, channel: str,
                              history: TimeHistory) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A channel with its own ``time`` column (``read_dataset`` leaves it out).

        Returns (its time stamps s, its values = scale * column converted to the canonical
        units (``units_of``), the file time of every sample of ``history``), all on the
        file's clock; rows where the channel's time is
        blank/NaN are not its samples, a blank value at a stamped time is a DataError.
        ``history.time_s`` runs on across joined segments, so each segment's file times
        are rebuilt as in ``load_time_history``: the first stamp at or after the segment
        start (and the usable start), then steps of 1 / rate.
        """
        ds = self.datasets[dataset]
        if not isinstance(ds, FileDataset):
            raise KeyError(f"dataset {dataset!r} has no data file")
        c = ds.channels[channel]
        assert c.time is not None
        key = f"channels.{channel}"
        try:
            with open_table(self.data_path(dataset), self.data_format(dataset),
                            allow_external=self.allow_outside_paths) as table:
                got: dict[str, np.ndarray] = {}
                for k, col in (("time", c.time), ("column", c.column)):
                    try:
                        got[k] = table.get(col)
                    except DataError as e:
                        raise e.located(key=f"{key}.{k}") from None
                t_file = table.get(ds.time) if ds.time is not None else None
        except FqcheckError as err:
            raise self.locate(err, dataset) from err
        t, x = got["time"], got["column"]
        if len(t) != len(x):
            raise self.error(f"channel {channel!r}: time column {c.time!r} has {len(t)} "
                             f"rows, column {c.column!r} {len(x)}",
                             f"datasets.{dataset}.{key}.time", cls=DataError)
        stamped = np.isfinite(t)
        bad = np.flatnonzero(stamped & ~np.isfinite(x))
        if bad.size:
            raise self.error(f"channel {channel!r} is not finite at its time stamp "
                             f"t = {t[bad[0]]:.6g} s (row {int(bad[0])})",
                             f"datasets.{dataset}.{key}.column", cls=DataError)
        dt = 1.0 / history.sample_rate_hz
        if t_file is None:
            t_file = np.arange(len(t)) * dt
        lo = t_file[0] + max(0.0, -min(
            (b.delay for b in ds.channels.values() if b.time is None), default=0.0))
        new_t = np.empty(len(history.time_s))
        starts = ([history.time_s[0]] if ds.segments is None else
                  [t_file[min(int(np.searchsorted(t_file, max(s0, lo) - 0.05 * dt)),
                              len(t_file) - 1)] for s0, _ in ds.segments])
        for (a, b), t0 in zip(history.segments, starts, strict=True):
            new_t[a:b] = t0 + np.arange(b - a) * dt
        return t[stamped], x[stamped] * (c.scale * self.units_of(dataset, channel)[1]), new_t

    def units_of(self, dataset: str, channel: str) -> tuple[str, float]:
        """(canonical units, factor from the stated units) of a file dataset's channel."""
        ds = self.datasets[dataset]
        if not isinstance(ds, FileDataset):
            raise KeyError(f"dataset {dataset!r} has no data file")
        return units_.to_canonical(ds.channels[channel].units, self.settings.units)

    def channels_of(self, dataset: str) -> tuple[str, ...]:
        return crossref.channel_names(self, dataset)

    def cost_for(self, fit: str) -> CostSettings:
        """``settings.cost`` with the keys the fit's ``cost`` gives replaced."""
        over = self.fits[fit].cost
        if over is None:
            return self.settings.cost
        given = {k: getattr(over, k) for k in over.model_fields_set}
        return self.settings.cost.model_copy(update=given)

    def omega_for(self, response: str) -> OmegaGrid:
        """``settings.omega`` with the keys the response's ``omega`` gives replaced
        (validated again: min < max)."""
        over = self.responses[response].omega
        if over is None:
            return self.settings.omega
        merged = self.settings.omega.model_dump() | {
            k: getattr(over, k) for k in over.model_fields_set
        }
        try:
            return OmegaGrid(**merged)
        except ValidationError as exc:
            raise self.error(f"omega grid: {_clean(exc.errors()[0]['msg'])}",
                             f"responses.{response}.omega") from None

    def coherence_threshold_for(self, response: str) -> float:
        r = self.responses[response]
        return (r.coherence_threshold if r.coherence_threshold is not None
                else self.settings.coherence_threshold)

    @property
    def fit_order(self) -> tuple[str, ...]:
        """Fits in an order where each comes after the fits it takes fixed values from."""
        return self._fit_order


JSON_SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"
SCHEMA_FILE = "docs/fqcheck-spec.schema.json"  # the committed copy the specs' modeline names


def json_schema() -> dict[str, Any]:
    """The spec's JSON Schema (for ``fqcheck schema`` and editors): draft 2020-12, as
    pydantic writes it, with ``$schema`` naming the dialect."""
    schema = SpecDocument.model_json_schema()
    schema["title"] = "fqcheck campaign spec, version 1"
    return {"$schema": JSON_SCHEMA_DIALECT, **schema}


def load_spec(
    path: str | Path,
    *,
    known_forms: Mapping[str, Sequence[str]] | None = None,
    known_criteria: Sequence[str] | None = None,
    check_files: bool = True,
    known_denominators: Mapping[str, Sequence[str]] | None = None,
) -> Spec:
    """Read, parse and validate a spec file.

    ``known_forms`` ({form name: parameter names}) and ``known_criteria`` (criterion
    ids), when given, are checked too; ``known_denominators`` ({form name: denominator
    parameter names}) checks that a reference to a simultaneous fit is unambiguous.
    ``check_files`` also requires every data file to exist.  Any problem is one SpecError
    (file, line, key, hint).
    """
    p = Path(path)
    fname = str(path)
    try:
        if p.is_dir():
            raise IsADirectoryError
        if p.exists() and not p.is_file():  # a FIFO or a device would block or never end
            raise SpecError("is not a regular file (a pipe or a device?)", file=fname)
        with open(p, "rb") as f:
            raw = f.read(MAX_SPEC_BYTES + 1)
    except FileNotFoundError:
        raise SpecError("spec file not found", file=fname) from None
    except IsADirectoryError:
        raise SpecError("is a directory, not a spec file", file=fname) from None
    except OSError as exc:
        raise SpecError(f"cannot read the spec: {_one_line(exc.strerror or str(exc))}",
                        file=fname) from None
    if len(raw) > MAX_SPEC_BYTES:
        raise SpecError(f"the spec is more than {MAX_SPEC_BYTES} bytes, which is not a spec",
                        file=fname)
    if b"\x00" in raw:
        raise SpecError("the spec contains NUL bytes (a binary file?)", file=fname,
                        line=raw[: raw.index(b"\x00")].count(b"\n") + 1)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise SpecError(f"the spec is not UTF-8 text (bad byte at offset {exc.start})",
                        file=fname, line=raw[: exc.start].count(b"\n") + 1) from None
    return _load_text(text, raw, p, fname, known_forms=known_forms,
                      known_criteria=known_criteria, check_files=check_files,
                      known_denominators=known_denominators)


def load_spec_text(
    text: str,
    path: str | Path,
    *,
    name: str | None = None,
    known_forms: Mapping[str, Sequence[str]] | None = None,
    known_criteria: Sequence[str] | None = None,
    check_files: bool = True,
    known_denominators: Mapping[str, Sequence[str]] | None = None,
) -> Spec:
    """A spec from its YAML ``text``, as if it were the file ``path`` (relative data paths
    resolve against its directory).  Errors name ``name`` (default: ``path``)."""
    if len(text.encode("utf-8")) > MAX_SPEC_BYTES:
        raise SpecError(f"the spec is more than {MAX_SPEC_BYTES} bytes", file=name or path)
    return _load_text(text, text.encode("utf-8"), Path(path), str(name or path),
                      known_forms=known_forms, known_criteria=known_criteria,
                      check_files=check_files, known_denominators=known_denominators)


def _load_text(
    text: str,
    raw: bytes,
    p: Path,
    fname: str,
    *,
    known_forms: Mapping[str, Sequence[str]] | None,
    known_criteria: Sequence[str] | None,
    check_files: bool,
    known_denominators: Mapping[str, Sequence[str]] | None,
) -> Spec:
    data, lines = load_yaml(text, fname)
    if not isinstance(data, dict):
        raise SpecError(f"the spec must be a mapping of keys (fqcheck, title, datasets, ...), "
                        f"not a {_kind(data)}", file=fname, line=lines.get((), 1))
    data, lines, origins = expand(data, lines, fname)
    try:
        spec = Spec.model_validate(data)
    except ValidationError as exc:
        raise _from_validation_error(exc, data, lines, fname, origins) from None

    def where(key: str, message: str, hint: str | None) -> SpecError:
        path = _to_path(key, lines)
        return SpecError(_one_line(message) + _from(origins, path), file=fname,
                         line=_nearest(lines, path), key=key,
                         hint=_one_line(hint) if hint else None)

    crossref.check(spec, p, where, known_forms=known_forms, known_criteria=known_criteria,
                   check_files=check_files, known_denominators=known_denominators)
    unitcheck.check(spec, where)
    deps = {fid: [(m.group(2), f"fits.{fid}.fixed.{k}")
                  for k, v in f.fixed.items()
                  if isinstance(v, str) and (m := crossref.REF_RE.match(v)) and
                  m.group(1) == "fits"]
            for fid, f in spec.fits.items()}
    spec._path = p.absolute()
    spec._display = fname if fname != str(p) else ""
    spec._text = text
    spec._sha256 = hashlib.sha256(raw).hexdigest()
    spec._lines = types.MappingProxyType(dict(lines))
    spec._origins = types.MappingProxyType(dict(origins))
    spec._fit_order = tuple(crossref.order(deps, where))
    return spec


# --- helpers ---------------------------------------------------------------------------


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _kind(v: Any) -> str:
    return {list: "list", str: "string", int: "number", float: "number", bool: "boolean",
            type(None): "null"}.get(type(v), type(v).__name__)


def _to_path(key: str, lines: Mapping[KeyPath, int]) -> KeyPath:
    """Dotted key -> key path; a numeric dotted part is a list index unless the file has
    a mapping key of that name there."""
    out: list[str | int] = []
    for part in parse_dotted(key):
        if isinstance(part, str) and part.isdigit() and (*out, part) not in lines:
            out.append(int(part))
        else:
            out.append(part)
    return tuple(out)


def _nearest(lines: Mapping[KeyPath, int], path: KeyPath) -> int | None:
    for n in range(len(path), -1, -1):
        if path[:n] in lines:
            return lines[path[:n]]
    return None


def _real_path(loc: tuple[Any, ...], data: Any, missing: bool) -> tuple[KeyPath, bool]:
    """Drop pydantic's union labels from ``loc``; returns (key path in the YAML, is a
    dict-key error)."""
    node = data
    out: list[str | int] = []
    key_error = False
    for i, el in enumerate(loc):
        if el == "[key]":
            key_error = True
            continue
        in_dict = isinstance(node, dict) and isinstance(el, str) and el in node
        in_list = isinstance(node, list) and isinstance(el, int) and 0 <= el < len(node)
        if in_dict or in_list:
            out.append(el)
            node = node[el]
        elif i == len(loc) - 1 and missing and not isinstance(el, int):
            out.append(el)
        # else: a union member label such as 'float', 'str' or '<file dataset>'
    return tuple(out), key_error


def _unwrap(tp: Any) -> list[Any]:
    """Annotated/Optional/Union -> the non-None member types."""
    while typing.get_origin(tp) is typing.Annotated:
        tp = typing.get_args(tp)[0]
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        out: list[Any] = []
        for a in typing.get_args(tp):
            if a is not type(None):
                out += _unwrap(a)
        return out
    return [tp]


def _allowed_keys(loc: tuple[Any, ...]) -> list[str]:
    """Keys the model at ``loc`` accepts (walks the schema along pydantic's loc)."""
    cands: list[Any] = [SpecDocument]
    for el in loc:
        nxt: list[Any] = []
        for tp in cands:
            for t in _unwrap(tp):
                if isinstance(el, str) and el in UNION_TAGS:
                    if UNION_TAGS[el] is not None and t is UNION_TAGS[el]:
                        nxt.append(t)
                    continue
                if isinstance(t, type) and issubclass(t, BaseModel):
                    if t.__name__ == el:
                        nxt.append(t)
                    elif el in t.model_fields:
                        nxt.append(t.model_fields[el].annotation)
                    continue
                origin = typing.get_origin(t)
                if origin is dict:
                    nxt.append(typing.get_args(t)[1])
                elif origin is list and isinstance(el, int):
                    nxt.append(typing.get_args(t)[0])
        cands = nxt or cands  # an unknown label (e.g. 'str') keeps the candidates
    keys: list[str] = []
    for tp in cands:
        for t in _unwrap(tp):
            if isinstance(t, type) and issubclass(t, BaseModel):
                keys += [k for k in t.model_fields if k not in keys]
    return keys


def _clean(msg: str) -> str:
    msg = re.sub(r"^(Value error|Assertion failed), ", "", msg)
    return msg.replace("Input should be", "must be").replace("Input", "value")


def _short(v: Any) -> str:
    r = repr(v)
    return r if len(r) <= 60 else r[:57] + "..."


def _describe(err: Mapping[str, Any], path: KeyPath, data: Any,
              key_error: bool) -> tuple[str, str | None]:
    typ = err["type"]
    last = path[-1] if path else ""
    if typ == "missing":
        return f"required key {last!r} is missing", None
    if typ == "extra_forbidden":
        allowed = _allowed_keys(tuple(err["loc"][:-1]))
        return f"unknown key {last!r}", crossref.did_you_mean(str(last), allowed)
    if key_error:
        return (f"invalid id {err['input']!r}: an id starts with a letter or '_' and uses only "
                "letters, digits, '_' and '-'"), None
    if typ == "dataset_kind":
        v = err["input"]
        present = [k for k in ("file", "model", "simulate") if isinstance(v, dict) and k in v]
        if not isinstance(v, dict):
            return f"a dataset must be a mapping, got {_short(v)}", None
        if present:
            return (f"a dataset needs exactly one of file, model, simulate; it has "
                    f"{' and '.join(present)}"), None
        return ("a dataset needs exactly one of file (measured), model (analytic) or simulate",
                crossref.did_you_mean(next(iter(v), ""), ("file", "model", "simulate"))
                if v else None)
    if typ == "units_error":
        ctx = err.get("ctx") or {}
        return str(ctx.get("message", err["msg"])), (str(ctx.get("hint")) or None
                                                     if ctx.get("hint") else None)
    if typ == "model_kind":
        return ("a model is either a transfer function {num, den, delay} or a state space "
                "{A, B, C, D, delay, input, output}, not both or neither"), None
    ctx = err.get("ctx") or {}
    if typ == "too_long":
        return (f"{ctx.get('actual_length', '?')} items; at most {ctx.get('max_length')} "
                "(fqcheck's limit, docs/reliability.md)"), None
    if typ == "string_too_long":
        got = err.get("input")
        n = len(got) if isinstance(got, str) else "?"
        return (f"a string of {n} characters; at most {ctx.get('max_length')} "
                "(fqcheck's limit, docs/reliability.md)"), None
    msg = _clean(err["msg"])
    hint = None
    if typ == "literal_error":
        options = re.findall(r"'([^']*)'|(\d+)", err["msg"])
        values = [a or b for a, b in options]
        got = err.get("input")
        if isinstance(got, str):
            hint = crossref.did_you_mean(got, values)
            if hint and hint.startswith("known:"):
                hint = None
    if typ in ("value_error", "assertion_error"):
        return msg, None
    return f"{msg}, got {_short(err.get('input'))}", hint


def _first(groups: Mapping[tuple[KeyPath, bool], list[Mapping[str, Any]]],
           lines: Mapping[KeyPath, int]) -> tuple[tuple[KeyPath, bool], list[Mapping[str, Any]]]:
    """The error to report: an unknown key beside a missing one (a misspelling) first,
    else the first in file order."""
    items = list(groups.items())
    missing_parents = {k[0][:-1] for k, errs in items if errs[0]["type"] == "missing"}
    for k, errs in items:
        if errs[0]["type"] == "extra_forbidden" and k[0][:-1] in missing_parents:
            return k, errs
    return min(items, key=lambda kv: _nearest(lines, kv[0][0]) or 0)


def _from(origins: Mapping[KeyPath, str], path: KeyPath) -> str:
    """' (from test_matrix.points[3] (line 40), rule ...)' for a generated key, else ''."""
    origin = origin_of(origins, path)
    return f" (from {origin})" if origin else ""


def _from_validation_error(exc: ValidationError, data: Any, lines: Mapping[KeyPath, int],
                           fname: str, origins: Mapping[KeyPath, str] | None = None
                           ) -> SpecError:
    groups: dict[tuple[KeyPath, bool], list[Mapping[str, Any]]] = {}
    e: Mapping[str, Any]
    for e in exc.errors(include_url=False):
        path, key_error = _real_path(tuple(e["loc"]), data, e["type"] == "missing")
        groups.setdefault((path, key_error), []).append(e)
    (path, key_error), errs = _first(groups, lines)
    descs = []
    for e in errs:
        d = _describe(e, path, data, key_error)
        if d not in descs:
            descs.append(d)
    if len(descs) == 1:
        message, hint = descs[0]
    else:  # a union: say what each alternative wanted
        kinds = [d[0].split(", got")[0] for d in descs]
        message = " or ".join(dict.fromkeys(kinds)) + f", got {_short(errs[0].get('input'))}"
        hint = next((d[1] for d in descs if d[1]), None)
    more = len(groups) - 1
    if more:
        message += f" (and {more} more error{'s' if more > 1 else ''})"
    message += _from(origins or {}, path)
    line = _nearest(lines, path)
    if key_error:  # the bad id is in the message; the key is the section holding it
        path = path[:-1]
    return SpecError(_one_line(message), file=fname, line=line, key=dotted(path) or None,
                     hint=_one_line(hint) if hint else None)


__all__ = ["Spec", "json_schema", "load_spec", "load_spec_text"]
