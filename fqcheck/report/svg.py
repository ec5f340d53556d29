"""SVG post-processing of the report figures, and their embedding as ``data:`` URIs.

matplotlib writes one ``<g>`` per artist, one ``<use>`` per marker and ids from a
hash; the PDF renderer pays per node. ``cleaned`` keeps the picture and drops the
rest; ids are prefixed with the figure id so several figures share one HTML page.
"""

from __future__ import annotations

import base64
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping

_SVG = "http://www.w3.org/2000/svg"
_XLINK = "http://www.w3.org/1999/xlink"
_HREFS = ("href", f"{{{_XLINK}}}href")
_URL = re.compile(r"url\(#([A-Za-z_][A-Za-z0-9_.-]*)\)")


def _flatten(root: ET.Element) -> None:
    """Splice attribute-less ``<g>`` wrappers into their parents and drop the metadata:
    matplotlib nests every artist in its own group, and each node costs the PDF
    renderer time without changing a pixel."""
    kept: list[ET.Element] = []
    for child in list(root):
        _flatten(child)
        if child.tag == f"{{{_SVG}}}metadata":
            continue
        if child.tag == f"{{{_SVG}}}g" and set(child.attrib) <= {"id"}:
            kept.extend(child)
        else:
            kept.append(child)
    root[:] = kept
    style = root.get("style")
    if style and root.tag != f"{{{_SVG}}}text":
        # presentation attributes: equivalent, and cheaper to render than CSS declarations
        del root.attrib["style"]
        for decl in style.split(";"):
            name, _, value = decl.partition(":")
            if name.strip() and value.strip():
                root.set(name.strip(), value.strip())


_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_PATH_TOKEN = re.compile(r"[MLQCZz]|" + _NUMBER.pattern)


def _translated(d: str, dx: float, dy: float) -> str | None:
    """An absolute M/L/Q/C/z path moved by (dx, dy); None for any other command."""
    out: list[str] = []
    k = 0
    for tok in _PATH_TOKEN.findall(d):
        if tok in "MLQCZz":
            out.append(tok)
            k = 0
            continue
        out.append(f"{float(tok) + (dx if k % 2 == 0 else dy):.3f}")
        k += 1
    if len("".join(out)) == 0 or re.sub(r"[MLQCZz\s,.eE0-9+-]", "", d):
        return None
    return " ".join(out)


def _use_key(el: ET.Element) -> tuple[object, ...]:
    return (el.tag, tuple(sorted((k, v) for k, v in el.attrib.items() if k not in ("x", "y"))))


def _compound(run: list[ET.Element], symbols: Mapping[str, ET.Element]) -> list[ET.Element]:
    """One ``<path>`` for a run of identical ``<use>`` markers (the run unchanged if the
    symbol is unknown or its path has commands other than M/L/Q/C/z)."""
    href = f"{{{_XLINK}}}href"
    first = run[0]
    sym = symbols.get((first.get(href) or "#")[1:])
    if sym is None:
        return run
    parts = []
    for u in run:
        d = _translated(sym.get("d", ""), float(u.get("x", 0)), float(u.get("y", 0)))
        if d is None:
            return run
        parts.append(d)
    attrs = {k: v for k, v in first.attrib.items() if k not in ("x", "y", href)}
    attrs.update({k: v for k, v in sym.attrib.items() if k not in ("id", "d")})
    return [ET.Element(f"{{{_SVG}}}path", {"d": " ".join(parts), **attrs})]


def _merge_markers(root: ET.Element) -> None:
    """Every run of ``<use>`` markers that share one symbol and style becomes one compound
    ``<path>``: the PDF renderer pays per node, and a sweep plot has hundreds of markers."""
    use = f"{{{_SVG}}}use"
    symbols = {el.get("id", ""): el for el in root.iter(f"{{{_SVG}}}path") if el.get("id")}
    for parent in root.iter():
        children = list(parent)
        if not any(c.tag == use for c in children):
            continue
        merged: list[ET.Element] = []
        run: list[ET.Element] = []
        for c in children:
            if c.tag == use and run and _use_key(c) == _use_key(run[0]):
                run.append(c)
                continue
            if run:
                merged.extend(_compound(run, symbols))
            run = [c] if c.tag == use else []
            if c.tag != use:
                merged.append(c)
        if run:
            merged.extend(_compound(run, symbols))
        parent[:] = merged


def _drop_unused_defs(root: ET.Element) -> None:
    refs: set[str] = set()
    for el in root.iter():
        for key, value in el.attrib.items():
            if key in _HREFS and value.startswith("#"):
                refs.add(value[1:])
            refs.update(_URL.findall(value))
    for parent in list(root.iter()):
        for child in list(parent):
            if child.tag != f"{{{_SVG}}}defs":
                continue
            for d in list(child):
                if d.get("id") not in refs and d.tag == f"{{{_SVG}}}path":
                    child.remove(d)
            if len(child) == 0:
                parent.remove(child)


def cleaned(svg_text: str, fig_id: str) -> str:
    """matplotlib's SVG made lean and embeddable: wrappers flattened, markers merged,
    unused definitions dropped, no unreferenced ids, the others prefixed with ``fig_id``
    (so several figures can share one HTML page)."""
    ET.register_namespace("", _SVG)
    ET.register_namespace("xlink", _XLINK)
    root = ET.fromstring(svg_text)
    _flatten(root)
    _merge_markers(root)
    _drop_unused_defs(root)
    refs: set[str] = set()
    for el in root.iter():
        for key, value in el.attrib.items():
            if key in _HREFS and value.startswith("#"):
                refs.add(value[1:])
            refs.update(_URL.findall(value))
    for el in root.iter():
        ident = el.get("id")
        if ident is None or el is root:
            continue
        if ident in refs:
            el.set("id", f"{fig_id}-{ident}")
        else:
            del el.attrib["id"]
    for el in root.iter():
        for key, value in el.attrib.items():
            if key in _HREFS and value.startswith("#"):
                el.set(key, f"#{fig_id}-{value[1:]}")
            elif "url(#" in value:
                el.set(key, _URL.sub(lambda m: f"url(#{fig_id}-{m.group(1)})", value))
    return ET.tostring(root, encoding="unicode") + "\n"


def to_data_uri(svg: str) -> str:
    """A ``data:image/svg+xml;base64`` URI: the figure stays vector and inside the page,
    and the renderer parses it as an image (fast) rather than as HTML elements."""
    return "data:image/svg+xml;base64," + base64.b64encode(svg.encode("utf-8")).decode("ascii")
