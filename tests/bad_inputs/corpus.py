"""The bad-input corpus runner: build a case on disk, run the CLI, judge stderr and the disk.

``cases.yaml`` beside this file holds the cases (its header says what each key means).
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from reliability.csvgen import corrupted_csv

from fqcheck.report.atomic import MARKER, MARKER_TEXT

CASES_FILE = Path(__file__).with_name("cases.yaml")
PREVIOUS_REPORT = {
    MARKER: MARKER_TEXT.encode("utf-8"),
    "report.pdf": b"%PDF-1.4\n% the previous report, which a failed run must not touch\n",
    "report.html": b"<html><body>previous report</body></html>\n",
    "results.json": b'{"verdict": "pass", "previous": true}\n',
}
LINE_RE = re.compile(r"^fqcheck: error: (?P<rest>.+)$")


def load_cases() -> list[dict[str, Any]]:
    cases = yaml.safe_load(CASES_FILE.read_text(encoding="utf-8"))
    ids = [c["id"] for c in cases]
    dup = {i for i in ids if ids.count(i) > 1}
    assert not dup, f"duplicate case ids {dup}"
    return list(cases)


@dataclass
class Built:
    root: Path          # the run's working directory (snapshot root)
    campaign: Path
    spec: Path
    out: Path
    argv: list[str]
    needs_non_root: bool
    cwd: Path
    env: dict[str, str]


def expand(text: str, expansions: Mapping[str, Any] | None) -> str:
    """``<<NAME>>`` in ``text`` -> ``expansions[NAME]`` = [piece, count]: the piece repeated
    ``count`` times, ``{i}`` in it numbered 1, 2, ... and ``{p}`` the number before."""
    for name, (piece, count) in (expansions or {}).items():
        piece = str(piece)
        if "{i}" in piece or "{p}" in piece:
            body = "".join(piece.replace("{i}", str(k)).replace("{p}", str(k - 1))
                           for k in range(1, int(count) + 1))
        else:
            body = piece * int(count)
        text = text.replace(f"<<{name}>>", body)
    return text


def build(case: Mapping[str, Any], tmp: Path) -> Built:
    campaign = tmp / "campaign"
    (campaign / "specs").mkdir(parents=True)
    (campaign / "data").mkdir()
    spec = campaign / "specs" / "case.yaml"
    if "spec_hex" in case:
        spec.write_bytes(bytes.fromhex(case["spec_hex"].replace(" ", "")))
    else:
        spec.write_text(expand(case["spec"], case.get("expand")), encoding="utf-8")
    out = campaign / "out"
    out.mkdir()
    for name, data in PREVIOUS_REPORT.items():
        (out / name).write_bytes(data)
    needs_non_root = False
    subst = {"spec": str(spec), "out": str(out), "campaign": str(campaign)}
    for rel, what in (case.get("files") or {}).items():
        path = campaign / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if what.get("dir"):
            path.mkdir()
        elif what.get("fifo"):
            os.mkfifo(path)
        elif "symlink" in what:
            os.symlink(what["symlink"].format(**subst), path)
        elif "h5" in what:
            from reliability.h5gen import write_h5

            recipe = {k: v.format(**subst) if isinstance(v, str) else v
                      for k, v in what["h5"].items()}
            write_h5(path, recipe)
        elif "raw_floats" in what:
            from reliability.csvgen import sweep_table
            from reliability.h5gen import raw_floats

            raw_floats(path, sweep_table()[what["raw_floats"]])
        elif "csv" in what:
            path.write_text(corrupted_csv(what["csv"]))
        elif "text" in what:
            path.write_text(what["text"], encoding="utf-8")
        elif "hex" in what:
            path.write_bytes(bytes.fromhex(what["hex"].replace(" ", "")))
        else:
            raise AssertionError(f"case {case['id']}: file {rel} has no content")
        if "mode" in what:
            os.chmod(path, what["mode"])
            needs_non_root = True
    argv = [expand(a, case.get("expand")).format(**subst)
            for a in case.get("args", ["run", "{spec}", "--out", "{out}"])]
    cwd = campaign if case.get("cwd") == "campaign" else tmp
    env = {k: str(v) for k, v in (case.get("env") or {}).items()}
    return Built(tmp, campaign, spec, out, argv, needs_non_root, cwd, env)


def snapshot(root: Path) -> dict[str, bytes | None]:
    """Every path under ``root`` (hidden ones too): file bytes, or None for a directory."""
    out: dict[str, bytes | None] = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in [*dirnames, *filenames]:  # a link: where it points, not what is there
            p = os.path.join(dirpath, name)
            if os.path.islink(p):
                out[os.path.relpath(p, root) + "@"] = os.fsencode(os.readlink(p))
        dirnames[:] = [d for d in dirnames if not os.path.islink(os.path.join(dirpath, d))]
        filenames = [f for f in filenames if not os.path.islink(os.path.join(dirpath, f))]
        for d in dirnames:
            out[os.path.relpath(os.path.join(dirpath, d), root) + "/"] = None
        for f in filenames:
            p = os.path.join(dirpath, f)
            if not os.path.isfile(p):  # a FIFO: never read it
                out[os.path.relpath(p, root)] = b"<not a regular file>"
                continue
            try:
                out[os.path.relpath(p, root)] = Path(p).read_bytes()
            except PermissionError:  # the chmod 000 case, when not root
                out[os.path.relpath(p, root)] = b"<unreadable>"
    return out


def judge(case: Mapping[str, Any], built: Built, rc: int, stdout: str, stderr: str) -> None:
    """Assert everything the corpus promises about one run (disk checked by the caller)."""
    exp = case["expect"]
    assert "Traceback" not in stderr, stderr
    raw = [c for c in stderr + stdout if c != "\n" and (ord(c) < 0x20 or 0x7f <= ord(c) < 0xa0)]
    assert not raw, f"raw control characters reached the terminal: {raw!r}"
    assert rc == 2, f"exit {rc}, want 2; stderr: {stderr!r}"
    lines = stderr.splitlines()
    assert len(lines) == 1, f"want one stderr line, got {len(lines)}: {stderr!r}"
    m = LINE_RE.match(lines[0])
    assert m, f"not 'fqcheck: error: ...': {lines[0]!r}"
    rest = m.group("rest")
    file = exp.get("file")
    where = str(built.spec) if file is None else None
    if where is not None:
        prefix = where + (f":{exp['line']}: " if exp.get("line") is not None else ":")
        assert rest.startswith(prefix), f"want it to start with {prefix!r}: {rest!r}"
    else:
        assert file in rest.split(": ")[0], f"want the file {file!r} named first: {rest!r}"
    if "key" in exp and exp["key"] is not None:
        assert f": {exp['key']}: " in rest, f"want key {exp['key']!r}: {rest!r}"
    body, _, hint = rest.partition(" (hint: ")
    assert exp["message"] in body, f"want message fragment {exp['message']!r}: {rest!r}"
    if "hint" in exp:
        assert exp["hint"] in hint, f"want hint fragment {exp['hint']!r}: {rest!r}"
    assert stdout == "", f"nothing on stdout for bad input, got {stdout!r}"
