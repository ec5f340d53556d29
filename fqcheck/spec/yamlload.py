"""Safe YAML loading that remembers where every key is.

``load_yaml(text, file)`` returns plain Python data (dicts, lists, str, int,
float, bool, None) and a table ``{key path: line}``: a key path is a tuple of
mapping keys (str) and sequence indices (int), the line is 1-based and points
at the mapping key (or at the start of a sequence item).  ``()`` maps to the
line of the document's first node.

It is stricter than ``yaml.safe_load`` on purpose:

- Only the core tags are accepted (map, seq, str, int, float, bool, null);
  any other tag (``!!python/object/apply:...``, ``!!binary``, ``!!set``, a local
  ``!foo``) is a SpecError and nothing is ever constructed from it.
- A key given twice in one mapping is a SpecError naming both lines.
- Mapping keys must be scalars and are taken as their source text, so
  ``on:``, ``no:`` or ``1:`` are the strings "on", "no", "1" (never bools/ints).
- Dates are not converted: ``2024-03-01`` stays the string "2024-03-01".
- ``1e-3`` is the float 0.001 (YAML 1.1 would read it as a string).
- Merge keys ``<<: *anchor`` are supported; explicit keys override merged ones.
- Alias expansion is capped at ``MAX_NODES`` constructed nodes (a "billion
  laughs" document is a SpecError, not an out-of-memory); nesting, in the text or
  through aliases, at ``MAX_DEPTH`` levels; an alias or merge key inside the node it
  names (a recursive document) is a SpecError.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from fqcheck.errors import SpecError

KeyPath = tuple[str | int, ...]
MAX_NODES = 200_000
MAX_DEPTH = 64

_CORE = "tag:yaml.org,2002:"
_SCALAR_TAGS = {_CORE + t for t in ("str", "int", "float", "bool", "null")}
_MERGE = _CORE + "merge"

_FLOAT_RE = re.compile(
    r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9][0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""",
    re.X,
)


class _Loader(yaml.SafeLoader):
    """SafeLoader without timestamp resolution and with ``1e-3`` floats, whose composer
    refuses nesting deeper than ``MAX_DEPTH`` (PyYAML composes recursively)."""

    file: str | None = None
    _depth = 0

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise SpecError(f"the document nests deeper than {MAX_DEPTH} levels",
                                file=self.file, line=mark.line + 1)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


_Loader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag not in (_CORE + "timestamp", _CORE + "float")]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(_CORE + "float", _FLOAT_RE, list("-+0123456789."))


def _tag_name(tag: str) -> str:
    return "!!" + tag[len(_CORE):] if tag.startswith(_CORE) else tag


class _Builder:
    def __init__(self, loader: _Loader, file: str | None) -> None:
        self.loader = loader
        self.file = file
        self.lines: dict[KeyPath, int] = {}
        self.count = 0
        self.active: set[int] = set()  # ids of the nodes being built (a cycle check)

    def error(self, message: str, node: Node, key: KeyPath = (),
              hint: str | None = None) -> SpecError:
        return SpecError(message, file=self.file, line=node.start_mark.line + 1,
                         key=dotted(key) or None, hint=hint)

    def build(self, node: Node, path: KeyPath) -> Any:
        self.count += 1
        if self.count > MAX_NODES:
            raise self.error(f"the document expands to more than {MAX_NODES} nodes "
                             "(alias/anchor explosion?)", node, path)
        if isinstance(node, ScalarNode):
            return self.scalar(node, path)
        if id(node) in self.active:
            raise self.error("recursive alias: an alias (*name) inside the node its anchor "
                             "names", node, path, hint="an anchor can only be used after "
                             "its node ends")
        self._enter(node, path)
        try:
            return self.collection(node, path)
        finally:
            self.active.discard(id(node))

    def _enter(self, node: Node, path: KeyPath) -> None:
        """Mark ``node`` as being built; nesting (by aliases and merges too) is capped."""
        if len(self.active) >= MAX_DEPTH:
            raise self.error(f"the document nests deeper than {MAX_DEPTH} levels (through "
                             "aliases or merge keys)", node, path[:4])
        self.active.add(id(node))

    def collection(self, node: Node, path: KeyPath) -> Any:
        if isinstance(node, MappingNode):
            if node.tag != _CORE + "map":
                raise self.error(f"YAML tag {_tag_name(node.tag)} is not allowed in a spec", node,
                                 path, hint="fqcheck specs use plain mappings, lists and scalars")
            return self.mapping(node, path)
        if isinstance(node, SequenceNode):
            if node.tag != _CORE + "seq":
                raise self.error(f"YAML tag {_tag_name(node.tag)} is not allowed in a spec", node,
                                 path, hint="fqcheck specs use plain mappings, lists and scalars")
            out = []
            for i, item in enumerate(node.value):
                self.lines.setdefault((*path, i), item.start_mark.line + 1)
                out.append(self.build(item, (*path, i)))
            return out
        raise self.error(f"unexpected YAML node {type(node).__name__}", node, path)

    def scalar(self, node: ScalarNode, path: KeyPath) -> Any:
        if node.tag not in _SCALAR_TAGS:
            raise self.error(f"YAML tag {_tag_name(node.tag)} is not allowed in a spec", node,
                             path, hint="fqcheck specs use plain mappings, lists and scalars")
        try:
            return self.loader.construct_object(node, deep=True)
        except (yaml.YAMLError, ValueError) as exc:
            raise self.error(f"bad scalar {node.value!r}: {_one_line(str(exc))}", node,
                             path) from None

    def mapping(self, node: MappingNode, path: KeyPath, merged_in: bool = False) -> dict[str, Any]:
        out: dict[str, Any] = {}
        seen: dict[str, int] = {}
        merged: list[MappingNode] = []
        for knode, vnode in node.value:
            if isinstance(knode, ScalarNode) and knode.tag == _MERGE:
                merged.extend(self._merge_sources(vnode, path))
                continue
            if not isinstance(knode, ScalarNode):
                raise self.error("a mapping key must be a plain word, not a list or mapping",
                                 knode, path)
            if knode.tag not in _SCALAR_TAGS:
                raise self.error(f"YAML tag {_tag_name(knode.tag)} is not allowed in a spec",
                                 knode, path)
            key = str(knode.value)
            line = knode.start_mark.line + 1
            if key in seen:
                raise self.error(f"duplicate key {key!r} (first given on line {seen[key]})",
                                 knode, (*path, key), hint="remove or rename one of them")
            seen[key] = line
            if merged_in:
                self.lines.setdefault((*path, key), line)
            else:
                self.lines[(*path, key)] = line
            out[key] = self.build(vnode, (*path, key))
        for src in merged:
            self._enter(src, path)
            try:
                merged_items = self.mapping(src, path, merged_in=True)
            finally:
                self.active.discard(id(src))
            for k, v in merged_items.items():
                out.setdefault(k, v)
        return out

    def _merge_sources(self, vnode: Node, path: KeyPath) -> list[MappingNode]:
        if isinstance(vnode, MappingNode):
            sources = [vnode]
        elif isinstance(vnode, SequenceNode) and all(isinstance(n, MappingNode)
                                                     for n in vnode.value):
            sources = list(vnode.value)
        else:
            raise self.error("a merge key '<<' needs a mapping or a list of mappings", vnode,
                             path)
        for src in sources:
            if id(src) in self.active:
                raise self.error("recursive merge: '<<' merges a mapping into itself", vnode,
                                 path, hint="an anchor can only be used after its node ends")
        return sources


def _one_line(text: str) -> str:
    return " ".join(text.split())


def dotted(path: KeyPath) -> str:
    """('datasets', 'a', 'segments', 1) -> 'datasets.a.segments[1]'."""
    out = ""
    for p in path:
        if isinstance(p, int):
            out += f"[{p}]"
        else:
            out += ("." if out else "") + p
    return out


def parse_dotted(key: str) -> list[str | int]:
    """'a.b[2].c' -> ['a', 'b', 2, 'c'] (a purely numeric dotted part stays a str)."""
    parts: list[str | int] = []
    for chunk in key.split("."):
        m = re.fullmatch(r"([^\[\]]*)((?:\[\d+\])*)", chunk)
        if not m:
            parts.append(chunk)
            continue
        if m.group(1):
            parts.append(m.group(1))
        parts.extend(int(i) for i in re.findall(r"\[(\d+)\]", m.group(2)))
    return parts


def load_yaml(text: str, file: str | Path | None = None) -> tuple[Any, dict[KeyPath, int]]:
    """Parse one YAML document safely; returns (data, {key path: 1-based line})."""
    fname = str(file) if file is not None else None
    try:
        loader = _Loader(text)
        loader.file = fname
    except yaml.reader.ReaderError as exc:  # a control character: checked before parsing
        where = text[: exc.position].count("\n") + 1
        char = exc.character if isinstance(exc.character, int) else ord(exc.character)
        raise SpecError(f"character U+{char:04X} is not allowed in YAML (a control "
                        "character?)", file=fname, line=where) from None
    try:
        node = loader.get_single_node()
        if node is None:
            raise SpecError("the spec is empty", file=fname, line=1,
                            hint="start with 'fqcheck: 1' and a 'title:'")
        builder = _Builder(loader, fname)
        builder.lines[()] = node.start_mark.line + 1
        data = builder.build(node, ())
        return data, builder.lines
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or "YAML syntax error"
        context = f" ({exc.context})" if exc.context else ""
        hint = "YAML indents with spaces, never tabs" if "\\t" in problem else None
        raise SpecError(f"YAML syntax error: {_one_line(problem + context)}",
                        file=fname, line=line, hint=hint) from None
    except yaml.YAMLError as exc:
        raise SpecError(f"YAML error: {_one_line(str(exc))}", file=fname) from None
    finally:
        loader.dispose()
