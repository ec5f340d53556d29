"""Spec stage: YAML -> validated, immutable Spec with line numbers."""
