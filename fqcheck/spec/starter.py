"""``fqcheck init RECORD``: a starter spec from a data file.

What it can read from the record, it writes: the columns (as channels), the time column
and the sample rate ((n - 1) / (t_last - t_first)), the units a header states
(``q [deg/s]``, ``q (deg/s)``; read by pint, ``fqcheck.data.units``), and the sweep
segments: the stretches where the most active input-like channel is excited.  What only
the engineer knows is marked ``TODO`` in a comment: the title, the condition, the
responses, fits and checks.  The starter validates as written (``fqcheck validate``).

Segments: the channel's deviation from its median, its RMS over 4 s windows; a sample is
*active* where that RMS exceeds 4 x its floor (the 1st percentile: the record's quiet
parts) plus 2 % of its peak, or 20 % of its peak if that is lower; active stretches closer
than 3 s are joined, and those of at least 20 s are the segments (a frequency sweep is tens
of seconds of continuous excitation, its amplitude often rising with frequency).  A sweep
begun with very little input is found late: the comment asks to check the segments
against the test card.  The channel is the first whose name looks like an
inceptor or control input (force, stick, column, pedal, wheel, elevator, ...), else the
one with the longest active time.
"""

from __future__ import annotations

import os
import re
import sys
from pathlib import Path

import numpy as np

from fqcheck.data import units as units_
from fqcheck.data.readers import detect_format, open_table
from fqcheck.errors import DataError, FqcheckError, SpecError

TIME_NAMES = ("time", "t", "time_s", "Time", "TIME", "t_s", "timestamp")
INPUT_HINTS = re.compile(r"force|stick|col|pedal|wheel|yoke|elev|aileron|rudder|inceptor|"
                         r"^d[a-z]{1,2}$|^F", re.I)
RMS_WINDOW_S = 4.0
FLOOR_FACTOR = 4.0
PEAK_FRACTION = 0.02
PEAK_CAP = 0.2
JOIN_S = 3.0
MIN_SEGMENT_S = 20.0
_UNIT_IN_NAME = re.compile(r"^\s*(?P<name>.*?)\s*(?:\[(?P<b>[^\]]+)\]|\((?P<p>[^)]+)\))\s*$")


def split_header(column: str) -> tuple[str, str | None]:
    """('q', 'deg/s') from 'q [deg/s]' or 'q (deg/s)'; (column, None) without units."""
    m = _UNIT_IN_NAME.match(column)
    if not m or not m.group("name"):
        return column, None
    return m.group("name"), (m.group("b") or m.group("p")).strip()


def channel_id(name: str, taken: set[str]) -> str:
    """A spec id from a column name: letters, digits, '_' and '-', starting with a letter."""
    cid = re.sub(r"[^A-Za-z0-9_\-]+", "_", name).strip("_-") or "channel"
    if not re.match(r"[A-Za-z_]", cid):
        cid = "c_" + cid
    base, k = cid, 2
    while cid in taken:
        cid, k = f"{base}_{k}", k + 1
    taken.add(cid)
    return cid


def active_segments(t: np.ndarray, x: np.ndarray) -> list[tuple[float, float]]:
    """The stretches of ``x`` excited as a sweep is (module docstring), in s."""
    fs = (len(t) - 1) / (t[-1] - t[0])
    n = max(1, round(RMS_WINDOW_S * fs))
    dev = np.nan_to_num(x - np.nanmedian(x))
    rms = np.sqrt(np.convolve(dev * dev, np.ones(n) / n, mode="same"))
    if not np.any(rms > 0):
        return []
    peak = float(np.max(rms))
    active = rms > min(FLOOR_FACTOR * np.percentile(rms, 1) + PEAK_FRACTION * peak,
                       PEAK_CAP * peak)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], active.astype(int), [0]])))
    runs = [[t[a], t[b - 1]] for a, b in zip(edges[::2], edges[1::2], strict=True)]
    joined: list[list[float]] = []
    for a, b in runs:
        if joined and a - joined[-1][1] < JOIN_S:
            joined[-1][1] = b
        else:
            joined.append([a, b])
    return [(float(a), float(b)) for a, b in joined if b - a >= MIN_SEGMENT_S]


def _rate(t: np.ndarray) -> float:
    rate = (len(t) - 1) / (t[-1] - t[0])
    nice = round(rate)
    return float(nice) if nice > 0 and abs(rate - nice) <= 1e-3 * rate else float(rate)


def starter_text(record: Path, spec_path: Path) -> str:
    """The starter spec for ``record``, to be written at ``spec_path``."""
    fmt = detect_format(record)
    with open_table(record, fmt) as table:
        names = list(table.names())
        columns: dict[str, np.ndarray] = {}
        for n in names:
            try:
                v = table.get(n)
            except DataError:
                continue  # a matrix or a non-numeric variable: listed, not read
            columns[n] = v
    time_col = next((n for n in names if split_header(n)[0] in TIME_NAMES and n in columns),
                    None)
    stem = channel_id(record.stem, set())
    rel = os.path.relpath(record.absolute(), spec_path.absolute().parent)
    campaign = spec_path.absolute().parent.parent
    outside = os.path.relpath(record.absolute(), campaign).startswith("..")
    out = [
        "# yaml-language-server: $schema=fqcheck-spec.schema.json",
        "# (for your editor: fqcheck schema > fqcheck-spec.schema.json)",
        f"# Starter spec written by `fqcheck init {record.name}`: what the record says is",
        "# filled in; every TODO is for you.  Then: fqcheck validate " + spec_path.name,
        "fqcheck: 1",
        "title: TODO campaign title            # the report's front page",
        'aircraft: ""                          # TODO aircraft or simulator',
        'purpose: ""                           # TODO why it was flown',
        'data_date: ""                         # TODO date of the data (ISO)',
    ]
    if outside:
        out.append("allow_outside_paths: true             # the record lies outside this "
                   "spec's campaign directory")
    out += ["datasets:", f"  {stem}:", f"    file: {rel}", "    description: TODO test "
            "point (test card, pilot, manoeuvre)"]
    if fmt not in (None, "csv"):
        out.append(f"    format: {fmt}")
    t = None
    if time_col is not None:
        t = columns[time_col]
        out.append(f"    time: {_yaml_str(time_col)}")
        ok = len(t) >= 2 and bool(np.all(np.isfinite(t))) and bool(np.all(np.diff(t) > 0))
        if ok:
            out.append(f"    sample_rate_hz: {_rate(t):g}            # from the time stamps: "
                       f"{len(t)} samples over {t[-1] - t[0]:.6g} s")
        else:
            t = None
    else:
        out += ["    time: null                        # TODO no time column found: name it,",
                "    sample_rate_hz: TODO_RATE         # or give the rate (t = k / rate)"]
    out.append("    channels:")
    taken: set[str] = set()
    ids: dict[str, str] = {}
    unread = [n for n in names if n not in columns]
    for n in names:
        if n == time_col or n not in columns:
            continue
        name, unit_text = split_header(n)
        cid = channel_id(name, taken)
        ids[n] = cid
        entry = f"column: {_yaml_str(n)}"
        note = ""
        if unit_text is not None:
            try:
                units_.parse(unit_text)
                entry += f", units: {_yaml_str(unit_text)}"
            except units_.UnitsError as exc:
                note = f"   # TODO units: the header says {unit_text!r}, pint: {exc.message}"
        else:
            note = "   # TODO units (e.g. deg/s, lbf, in, g)"
        out.append(f"      {cid}: {{{entry}}}{note}")
    for n in unread:
        out.append(f"      # {n}: not a numeric vector (a matrix? name a column as "
                   f"'{n}[:, k]', 0-based)")
    pick = _sweep_channel(columns, ids, t)
    if t is not None and pick is not None:
        segs = active_segments(t, columns[pick])
        if segs:
            text = ", ".join(f"[{a:.6g}, {b:.6g}]" for a, b in segs)
            out.append(f"    segments: [{text}]")
            out.append(f"    # TODO check the segments against the test card: found where "
                       f"{ids[pick]} is excited")
            out.append("    # (4 s RMS above 4x its quiet level, stretches of 20 s or more)")
        else:
            out.append(f"    # segments: TODO none found ({ids[pick]} shows no stretch of "
                       "20 s of excitation); [[t0, t1], ...] in s")
    out += [
        "    condition: {}                      # TODO e.g. {config: cruise, altitude_ft: "
        "31000, V_tas_mps: 230}",
        "responses: {}",
        f"  # TODO e.g. q_{stem}: {{dataset: {stem}, input: <inceptor>, output: <response>}}",
        "fits: {}",
        "  # TODO e.g. q_fit: {response: ..., form: pitch_rate_sp, range: [0.3, 10]}"
        "  (fqcheck criteria; docs/loes.md)",
        "checks: []",
        "  # TODO e.g. - {criterion: cap, fit: q_fit}",
    ]
    return "\n".join(out) + "\n"


def _sweep_channel(columns: dict[str, np.ndarray], ids: dict[str, str],
                   t: np.ndarray | None) -> str | None:
    cands = [n for n in ids if np.all(np.isfinite(columns[n]))]
    if t is None or not cands:
        return None
    for n in cands:
        if INPUT_HINTS.search(split_header(n)[0]):
            return n
    return max(cands, key=lambda n: sum(b - a for a, b in active_segments(t, columns[n])))


def _yaml_str(s: str) -> str:
    if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_./\-]*", s) and s.lower() not in (
            "null", "true", "false", "yes", "no", "on", "off", "y", "n"):
        return s
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def write_starter(record: Path, out: str | None, *, force: bool = False) -> Path | None:
    """Write the starter spec (``out`` '-' prints it and returns None)."""
    if not record.is_file():
        raise DataError("no such data file", file=record)
    target = Path(out) if out not in (None, "-") else Path(f"{record.stem}.yaml")
    try:
        text = starter_text(record, target)
    except FqcheckError as err:
        raise err.located(file=record) from None
    if out == "-":
        sys.stdout.write(text)
        return None
    if target.exists() and not force:
        raise SpecError("exists; not replaced", file=target,
                        hint="--force replaces it, --out names another file")
    tmp = target.with_name(f".{target.name}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, target)
    return target


__all__ = ["active_segments", "split_header", "starter_text", "write_starter"]
