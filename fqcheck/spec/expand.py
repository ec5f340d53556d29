"""Specs that scale: channel sets, dataset defaults and a test matrix, expanded by rule.

Runs on the parsed YAML (plain data and its line table) before the schema, so everything
it generates is validated like what a user writes, and every generated key keeps a line:
that of the template or table cell it came from.  ``origins`` maps a generated item (a
dataset, a response, a fit, a check, a comparison) to where it came from, e.g.
``test_matrix.points[3] (line 40), rule test_matrix.fits.q_{id} (line 52)``; errors at a
generated key end with it (``Spec.error``, the loader).

* ``channel_sets: {name: {channel: {column, units, ...}}}``; a file dataset (or test point)
  with ``channel_set: name`` starts from that set's channels; its own ``channels`` replace
  keys of a channel (``q: {delay: 0.012}``) or add channels.
* ``dataset_defaults``: keys of a file dataset every file dataset starts from (its own keys
  win; ``condition`` and ``channels`` merge key by key).
* ``test_matrix``: ``columns`` (names) and ``points`` (one row per test point, a list of
  values in column order) expand into datasets (column ``id``; the columns that are
  dataset keys; dotted columns such as ``channels.q.delay`` set that key; every other
  column is a ``condition`` entry unless listed in ``rule_columns``) and, for every row, the
  rules under ``dataset`` (a template of dataset keys), ``responses``, ``phugoid``, ``fits``,
  ``checks``, ``comparisons``, ``timing_checks`` (a response's or phugoid's ``dataset``
  defaults to the row's ``id``).  In a rule, ``"{column}"`` in a string is that row's
  value (a string that is exactly ``"{column}"`` keeps the value's type); ``where:
  {column: pattern}`` limits a rule to the rows that match (glob, after the row's values
  are put into the pattern), ``unless:`` excludes rows.  A list value ``{each: template,
  where: ..., unless: ...}`` is the template over every matching row (e.g. the other
  flight conditions of a spread test).  Mapping rules expand rule by rule; in a list
  Rules expand point by point (a test point's responses, fits, checks and timing checks
  together, in rule order), comparisons rule by rule (they pair points; grouped by claim).
"""

from __future__ import annotations

import copy
import fnmatch
import re
import string
from collections.abc import Mapping
from typing import Any

from fqcheck.errors import SpecError
from fqcheck.spec.yamlload import KeyPath, dotted

DATASET_KEYS = ("file", "format", "time", "sample_rate_hz", "channels", "channel_set",
                "segments", "condition", "description")
SECTIONS = ("responses", "phugoid", "fits", "checks", "comparisons", "timing_checks")
MATRIX_KEYS = ("columns", "points", "rule_columns", "dataset", *SECTIONS)
_WHOLE = re.compile(r"^\{([A-Za-z_][A-Za-z0-9_.]*)\}$")

Lines = dict[KeyPath, int]


class _Expander:
    def __init__(self, data: dict[str, Any], lines: Lines, fname: str) -> None:
        self.data, self.lines, self.fname = data, lines, fname
        self.origins: dict[KeyPath, str] = {}

    def error(self, path: KeyPath, message: str, hint: str | None = None) -> SpecError:
        line = next((self.lines[path[:n]] for n in range(len(path), -1, -1)
                     if path[:n] in self.lines), None)
        return SpecError(message, file=self.fname, line=line, key=dotted(path) or None,
                         hint=hint)

    def where(self, path: KeyPath) -> str:
        line = self.lines.get(path)
        return dotted(path) + (f" (line {line})" if line else "")

    def graft(self, src: KeyPath, dst: KeyPath) -> None:
        """Lines of every key under ``src`` given to the same keys under ``dst`` (where
        ``dst`` has none of its own)."""
        n = len(src)
        for k, v in list(self.lines.items()):
            if k[:n] == src:
                self.lines.setdefault(dst + k[n:], v)

    # --- channel sets and defaults ------------------------------------------------
    def channel_sets(self) -> dict[str, Any]:
        sets = self.data.get("channel_sets") or {}
        if not isinstance(sets, dict):
            raise self.error(("channel_sets",), "channel_sets must map a set name to its "
                             "channels")
        return sets

    def file_dataset(self, ds: dict[str, Any], path: KeyPath, defaults: dict[str, Any],
                     defaults_path: KeyPath) -> dict[str, Any]:
        out = copy.deepcopy(defaults)
        self.graft(defaults_path, path)
        for k, v in ds.items():
            if k in ("condition", "channels") and isinstance(v, dict) and \
                    isinstance(out.get(k), dict):
                out[k] = {**out[k], **v} if k == "condition" else _merge_channels(out[k], v)
            else:
                out[k] = v
        name = out.get("channel_set")
        if name is None:
            return out
        sets = self.channel_sets()
        if not isinstance(name, str) or name not in sets:
            from fqcheck.spec.crossref import did_you_mean

            raise self.error((*path, "channel_set"), f"no channel set {name!r}",
                             did_you_mean(str(name), sets))
        base = sets[name]
        if not isinstance(base, dict):
            raise self.error(("channel_sets", name), "a channel set maps channel names to "
                             "channels")
        self.graft(("channel_sets", name), (*path, "channels"))
        own = out.get("channels")
        out["channels"] = _merge_channels(copy.deepcopy(base),
                                          own if isinstance(own, dict) else {})
        return out

    def defaults(self) -> dict[str, Any]:
        d = self.data.get("dataset_defaults") or {}
        if not isinstance(d, dict):
            raise self.error(("dataset_defaults",), "dataset_defaults must be a mapping of "
                             "file-dataset keys")
        for k in d:
            if k not in DATASET_KEYS:
                from fqcheck.spec.crossref import did_you_mean

                raise self.error(("dataset_defaults", k), f"{k!r} is not a key of a file "
                                 "dataset", did_you_mean(k, DATASET_KEYS))
        return d

    # --- the test matrix ----------------------------------------------------------
    def rows(self, m: dict[str, Any]) -> list[tuple[dict[str, Any], KeyPath]]:
        cols = m.get("columns")
        if not (isinstance(cols, list) and cols and all(isinstance(c, str) for c in cols)):
            raise self.error(("test_matrix", "columns"), "columns must list the column names "
                             "of the points, e.g. [id, file, segments, config, test_card]")
        if "id" not in cols:
            raise self.error(("test_matrix", "columns"), "the columns need 'id' (the "
                             "dataset id of each test point)")
        dup = sorted({c for c in cols if cols.count(c) > 1})
        if dup:
            raise self.error(("test_matrix", "columns"), f"column(s) named twice: {dup}")
        points = m.get("points") or []
        if not isinstance(points, list):
            raise self.error(("test_matrix", "points"), "points must be a list of rows")
        out = []
        for i, row in enumerate(points):
            p: KeyPath = ("test_matrix", "points", i)
            if not isinstance(row, list) or len(row) != len(cols):
                n = len(row) if isinstance(row, list) else "not a list"
                raise self.error(p, f"a row has one value per column ({len(cols)}: "
                                 f"{', '.join(cols)}), this one {n}")
            out.append((dict(zip(cols, row, strict=True)), p))
        return out

    def fmt(self, value: Any, row: Mapping[str, Any], path: KeyPath) -> Any:
        """Put the row's values into a template (strings; lists and mappings recursively)."""
        if isinstance(value, str):
            whole = _WHOLE.match(value)
            try:
                if whole and whole.group(1) in row:
                    return copy.deepcopy(row[whole.group(1)])
                return string.Formatter().vformat(value, (), row)
            except KeyError as exc:
                raise self.error(path, f"no column {exc.args[0]!r} for the template "
                                 f"{value!r}", "columns: " + ", ".join(row)) from None
            except (ValueError, IndexError) as exc:
                raise self.error(path, f"bad template {value!r}: {exc}",
                                 "write {column}; a literal brace is {{ or }}") from None
        if isinstance(value, list):
            return [self.fmt(v, row, (*path, i)) for i, v in enumerate(value)]
        if isinstance(value, dict):
            return {self.fmt(k, row, path) if isinstance(k, str) else k:
                    self.fmt(v, row, (*path, k)) for k, v in value.items()}
        return value

    def matches(self, rule: Mapping[str, Any], row: Mapping[str, Any], here: Mapping[str, Any],
                path: KeyPath) -> bool:
        for key, want in (("where", True), ("unless", False)):
            cond = rule.get(key)
            if cond is None:
                continue
            if not isinstance(cond, dict):
                raise self.error((*path, key), f"{key} maps columns to patterns")
            for col, pat in cond.items():
                if col not in row:
                    raise self.error((*path, key, col), f"no column {col!r}",
                                     "columns: " + ", ".join(row))
                hit = fnmatch.fnmatchcase(str(row[col]),
                                          str(self.fmt(pat, here, (*path, key, col))))
                if hit != want:
                    return False
        return True

    def queries(self, value: Any, row: Mapping[str, Any], rows: list[tuple[dict[str, Any],
                KeyPath]], path: KeyPath) -> Any:
        """``{each: template, where, unless}`` -> the list of it over the matching rows."""
        if isinstance(value, dict) and "each" in value and set(value) <= {"each", "where",
                                                                         "unless"}:
            return [self.fmt(value["each"], other, (*path, "each")) for other, _ in rows
                    if self.matches(value, other, row, path)]
        if isinstance(value, dict):
            return {k: self.queries(v, row, rows, (*path, k)) for k, v in value.items()}
        if isinstance(value, list):
            return [self.queries(v, row, rows, (*path, i)) for i, v in enumerate(value)]
        return value

    def rule(self, body: Any, row: dict[str, Any], rows: list[Any], rule_path: KeyPath,
             row_path: KeyPath) -> Any:
        body = {k: v for k, v in body.items() if k not in ("where", "unless")}
        return self.fmt(self.queries(body, row, rows, rule_path), row, rule_path)

    def matrix(self, defaults: dict[str, Any]) -> None:
        m = self.data.get("test_matrix")
        if m is None:
            return
        if not isinstance(m, dict):
            raise self.error(("test_matrix",), "test_matrix must be a mapping (columns, "
                             "points, rules)")
        for k in m:
            if k not in MATRIX_KEYS:
                from fqcheck.spec.crossref import did_you_mean

                raise self.error(("test_matrix", k), f"unknown key {k!r}",
                                 did_you_mean(k, MATRIX_KEYS))
        rows = self.rows(m)
        rule_cols = set(m.get("rule_columns") or [])
        unknown = rule_cols - set(m["columns"])
        if unknown:
            raise self.error(("test_matrix", "rule_columns"), f"not columns: {sorted(unknown)}")
        datasets = self.data.setdefault("datasets", {}) or {}
        self.data["datasets"] = datasets
        template = m.get("dataset") or {}
        for row, rp in rows:
            ds_id = row["id"]
            if not isinstance(ds_id, str):
                raise self.error((*rp, 0), f"a test point's id is a string, got {ds_id!r}")
            cols = list(m["columns"])
            if ds_id in datasets:
                first = self.lines.get(("datasets", ds_id))
                raise self.error((*rp, cols.index("id")), f"dataset {ds_id!r} is also "
                                 f"given under datasets (line {first})")
            ds: dict[str, Any] = self.fmt(copy.deepcopy(template), row, ("test_matrix",
                                                                         "dataset"))
            dst: KeyPath = ("datasets", ds_id)
            self.graft(("test_matrix", "dataset"), dst)
            for j, col in enumerate(cols):
                if col == "id" or col in rule_cols:
                    continue
                keys = col.split(".") if "." in col else (
                    [col] if col in DATASET_KEYS else ["condition", col])
                node = ds
                for k in keys[:-1]:
                    node = node.setdefault(k, {})
                node[keys[-1]] = copy.deepcopy(row[col])
                self.graft((*rp, j), (*dst, *keys))
            self.lines.setdefault(dst, self.lines.get(rp, 0))
            datasets[ds_id] = self.file_dataset(ds, dst, defaults, ("dataset_defaults",))
            self.origins[dst] = self.where(rp)
        for section in SECTIONS:
            self.section(m, section, rows)

    def section(self, m: dict[str, Any], section: str, rows: list[Any]) -> None:
        rules = m.get(section)
        if rules is None:
            return
        base: KeyPath = ("test_matrix", section)
        if section in ("responses", "phugoid", "fits"):
            if not isinstance(rules, dict):
                raise self.error(base, f"{section} rules map an id template to an entry")
            items = [((*base, key), body, key) for key, body in rules.items()]
            target: dict[str, Any] | list[Any] = self.data.get(section) or {}
        else:
            if not isinstance(rules, list):
                raise self.error(base, f"{section} rules are a list")
            items = [((*base, i), body, None) for i, body in enumerate(rules)]
            target = self.data.get(section) or []
        self.data[section] = target
        if section == "comparisons":  # rule by rule: comparisons pair points, by claim
            order = [(it, r) for it in items for r in rows]
        else:  # point by point: a test point's responses, fits and checks together
            order = [(it, r) for r in rows for it in items]
        for (rule_path, body, key), (row, row_path) in order:
            if not isinstance(body, dict):
                raise self.error(rule_path, "a rule is a mapping")
            if not self.matches(body, row, row, rule_path):
                continue
            item = self.rule(body, row, rows, rule_path, row_path)
            origin = f"{self.where(row_path)}, rule {self.where(rule_path)}"
            if isinstance(target, dict):
                item_id = self.fmt(key, row, rule_path)
                if item_id in target:
                    raise self.error(rule_path, f"{section} id {item_id!r} made twice (also "
                                     f"{self.origins.get((section, item_id), 'given explicitly')})")
                if section in ("responses", "phugoid"):
                    item.setdefault("dataset", row["id"])
                target[item_id] = item
                dst: KeyPath = (section, item_id)
            else:
                dst = (section, len(target))
                target.append(item)
            self.graft(rule_path, dst)
            self.lines.setdefault(dst, self.lines.get(rule_path, 0))
            self.origins[dst] = origin


def _merge_channels(base: dict[str, Any], own: dict[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for name, ch in own.items():
        if isinstance(ch, dict) and isinstance(out.get(name), dict):
            out[name] = {**out[name], **ch}
        else:
            out[name] = ch
    return out


def expand(data: dict[str, Any], lines: Lines, fname: str
           ) -> tuple[dict[str, Any], Lines, dict[KeyPath, str]]:
    """(expanded data, lines with the generated keys', origins of the generated items)."""
    if not any(k in data for k in ("channel_sets", "dataset_defaults", "test_matrix")):
        return data, lines, {}
    data = copy.deepcopy(data)
    ex = _Expander(data, dict(lines), fname)
    defaults = ex.defaults()
    datasets = data.get("datasets")
    if isinstance(datasets, dict):
        for ds_id, ds in list(datasets.items()):
            if isinstance(ds, dict) and not ({"model", "simulate"} & set(ds)):
                datasets[ds_id] = ex.file_dataset(ds, ("datasets", ds_id), defaults,
                                                  ("dataset_defaults",))
    ex.matrix(defaults)
    return data, ex.lines, ex.origins


def origin_of(origins: Mapping[KeyPath, str], path: KeyPath) -> str | None:
    """Where the generated item holding ``path`` came from (None: written as it is)."""
    for n in range(len(path), 0, -1):
        if path[:n] in origins:
            return origins[path[:n]]
    return None

__all__ = ["expand", "origin_of"]
