"""Spec stage: YAML -> validated, immutable Spec with line numbers.

    spec = load_spec("specs/717_column.yaml")
    spec.datasets["orig_cruise"].channels["q"].column
    spec.line_of("datasets.orig_cruise.channels.q.column")

``docs/spec.md`` documents every key.
"""

from fqcheck.spec.loader import Spec, json_schema, load_spec, load_spec_text

__all__ = ["Spec", "json_schema", "load_spec", "load_spec_text"]
