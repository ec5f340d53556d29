"""fqcheck as a library: the CLI's run and validate from Python, same numbers.

    import fqcheck
    results = fqcheck.run("specs/717_column.yaml")           # the frozen Results
    results = fqcheck.run(spec_dict, base_dir="specs")       # a spec as a mapping
    results.fits["col_orig_cruise"].params["zeta"].value     # the report's numbers
    fqcheck.run("specs/717_column.yaml", out="reports/x")    # and the report, as `fqcheck run`
    spec = fqcheck.load("specs/717_column.yaml")             # validate only (`fqcheck validate`)

A spec given as a mapping is the YAML document as Python data.  Its relative ``file``
paths resolve against ``base_dir`` (default: the current directory), exactly as if the
mapping were the file ``<base_dir>/<name>.yaml`` (``name`` default ``spec``; the campaign
directory is then ``base_dir``'s parent).  The mapping is written out as YAML first, so
the Results carry its text and SHA-256 like a file's, and an error names ``<name>``, the
line of that YAML text and the key.  Where a spec wants a ``model`` (a model dataset, a
simulation), a python-control system (``control.tf``, ``control.ss``) may stand in for the
mapping; its delay is 0 unless given with ``fqcheck.interop.model_spec(sys, delay=...)``.
numpy numbers and arrays are taken as Python numbers and lists.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fqcheck.errors import FqcheckError, SpecError

if TYPE_CHECKING:
    from fqcheck.report.results import Results
    from fqcheck.spec import Spec

SpecSource = str | Path | Mapping[str, Any]


def known_forms() -> dict[str, tuple[str, ...]]:
    """{form name: parameter names} of the registered LOES forms (imports no scipy)."""
    from fqcheck.loes.forms import FORMS

    return {name: form.param_names for name, form in FORMS.items()}


def known_denominators() -> dict[str, tuple[str, ...]]:
    """{form name: denominator parameter names} (a reference into a simultaneous fit must
    name one parameter)."""
    from fqcheck.loes.forms import FORMS

    return {name: tuple(form.denominator_params) for name, form in FORMS.items()}


def known_criteria() -> tuple[str, ...]:
    from fqcheck.criteria.registry import CRITERION_IDS

    return CRITERION_IDS


def load(spec: SpecSource, *, base_dir: str | Path | None = None, name: str = "spec",
         check_files: bool = True) -> Spec:
    """Load and validate a spec (a path, or a mapping: see the module docstring) against
    the forms and criteria this build knows; one located SpecError when it is bad."""
    from fqcheck.spec import load_spec, load_spec_text

    if isinstance(spec, str | Path):
        return _with_checks_set_up(load_spec(
            spec, known_forms=known_forms(), known_criteria=known_criteria(),
            known_denominators=known_denominators(), check_files=check_files))
    if not isinstance(spec, Mapping):
        raise SpecError(f"a spec is a path or a mapping, not {type(spec).__name__}",
                        file=f"<{name}>")
    text = spec_text(spec)
    path = Path(base_dir if base_dir is not None else ".").absolute() / f"{name}.yaml"
    return _with_checks_set_up(load_spec_text(
        text, path, name=f"<{name}>", known_forms=known_forms(),
        known_criteria=known_criteria(), check_files=check_files,
        known_denominators=known_denominators()))


def _with_checks_set_up(spec: Spec) -> Spec:
    """``spec``, once every check's criterion options and boundary set are known good
    (data-free, as ``run`` sets them up: ``fqcheck.criteria.setup``)."""
    from fqcheck.criteria.setup import check_boundaries, check_options

    for i, chk in enumerate(spec.checks):
        try:
            check_options(chk, spec.settings)
            check_boundaries(chk.boundaries, spec.settings)
        except FqcheckError as err:
            where = f"checks[{i}].{err.key}" if err.key else f"checks[{i}]"
            raise spec.error(err.message, where, err.hint, type(err)) from err
    return spec


def run(spec: SpecSource | Spec, *, out: str | Path | None = None,
        base_dir: str | Path | None = None, name: str = "spec") -> Results:
    """Run a campaign: the frozen Results ``fqcheck run`` reports.  With ``out`` the report
    (report.pdf, report.html, results.json) is written there too, atomically."""
    from fqcheck import pipeline
    from fqcheck.report import atomic
    from fqcheck.report.writer import write_report
    from fqcheck.spec import Spec

    if out is not None:
        atomic.check_output_dir(Path(out))
    loaded = spec if isinstance(spec, Spec) else load(spec, base_dir=base_dir, name=name)
    results = pipeline.run(loaded)
    if out is not None:
        with atomic.atomic_directory(Path(out)) as tmp:
            write_report(results, tmp)
    return results


def spec_text(spec: Mapping[str, Any]) -> str:
    """The YAML text of a spec mapping (python-control systems as models, numpy values as
    Python numbers), as ``load`` reads it."""
    import yaml

    return yaml.safe_dump(_plain(spec, ()), sort_keys=False, allow_unicode=True,
                          default_flow_style=None, width=100)


def _plain(value: Any, key: tuple[str, ...]) -> Any:
    from fqcheck.interop import is_control_system, model_spec

    if is_control_system(value):
        return model_spec(value)
    if isinstance(value, Mapping):
        return {str(k): _plain(v, (*key, str(k))) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v, key) for v in value]
    if isinstance(value, Path):
        return str(value)
    tolist = getattr(value, "tolist", None)  # numpy arrays and scalars
    if callable(tolist) and type(value).__module__ == "numpy":
        return _plain(tolist(), key)
    return value


__all__ = ["known_criteria", "known_forms", "load", "run", "spec_text"]
