"""Versions of the software behind a report (provenance appendix and results.json).

Every package that can change a number or a byte of the PDF is named: the numeric stack
(numpy, scipy, the BLAS numpy runs on, python-control), the spec's parser and schema
(PyYAML, pydantic), the readers a campaign used (h5py, pyarrow: recorded by the
pipeline), and the report's renderers down to the native text libraries (matplotlib,
Jinja2, WeasyPrint, pydyf, fontTools, Pango, HarfBuzz).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import platform
from functools import cache
from importlib import metadata

from fqcheck import __version__
from fqcheck.report.results import Results

#: Distributions every report names (key in the table -> distribution name).
REPORTED = {
    "numpy": "numpy",
    "scipy": "scipy",
    "control": "control",
    "pydantic": "pydantic",
    "pint": "Pint",
    "pyyaml": "PyYAML",
    "jinja2": "Jinja2",
    "matplotlib": "matplotlib",
    "weasyprint": "weasyprint",
    "pydyf": "pydyf",
    "fonttools": "fonttools",
}

NOT_INSTALLED = "not installed"


def distribution_version(dist: str) -> str:
    """The installed version of distribution ``dist``, or "not installed"."""
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return NOT_INSTALLED


def _c_version(names: tuple[str, ...], symbol: str) -> str:
    """The version string a native library reports through ``symbol`` (a C function
    returning ``const char *``), or "not installed"."""
    for name in names:
        path = ctypes.util.find_library(name) or None
        candidates = [path] if path else []
        candidates += [f"lib{name}.so.0", f"lib{name}.so", f"lib{name}.0.dylib"]
        for candidate in candidates:
            try:
                lib = ctypes.CDLL(candidate)
            except OSError:
                continue
            fn = getattr(lib, symbol, None)
            if fn is None:
                continue
            fn.restype = ctypes.c_char_p
            value = fn()
            if value:
                return str(value.decode("ascii", "replace"))
    return NOT_INSTALLED


@cache
def native_versions() -> dict[str, str]:
    """Pango and HarfBuzz (WeasyPrint's text layout and shaping) and the BLAS numpy
    calls (its rounding can move the last digits of a fit)."""
    out = {
        "pango": _c_version(("pango-1.0",), "pango_version_string"),
        "harfbuzz": _c_version(("harfbuzz",), "hb_version_string"),
    }
    try:
        from threadpoolctl import threadpool_info

        blas = [i for i in threadpool_info() if i.get("user_api") == "blas"]
    except Exception:  # provenance must never fail a run
        blas = []
    if blas:
        # sorted: the libraries' load order depends on which module imported them first
        out["blas"] = ", ".join(sorted(
            f"{i.get('internal_api', '?')} {i.get('version', '?')}" for i in blas))
    return out


def software_versions(results: Results) -> dict[str, str]:
    """``results.versions`` (what the pipeline recorded: fqcheck and the readers it used)
    completed with python, the distributions in ``REPORTED`` and :func:`native_versions`."""
    out = {"fqcheck": __version__, "python": platform.python_version()}
    out.update(results.versions)
    for key, dist in REPORTED.items():
        out.setdefault(key, distribution_version(dist))
    for key, value in native_versions().items():
        out.setdefault(key, value)
    return out
