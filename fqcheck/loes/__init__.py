"""LOES stage: low-order equivalent system fits -> FitResult.

    from fqcheck.loes import fit, convention, fit_report
    res = fit([fr], "second_order", (0.3, 30))

Names are imported on first use (PEP 562), so ``fqcheck.loes.forms`` alone (the form
registry ``fqcheck validate`` needs) does not load scipy.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from fqcheck.loes.cost import convention, cost_frequencies
    from fqcheck.loes.crb import cramer_rao, fisher_information, record_lines
    from fqcheck.loes.fitting import fit
    from fqcheck.loes.forms import FORMS, Form, custom_form, get_form
    from fqcheck.loes.mismatch import mismatch
    from fqcheck.loes.phugoid import PhugoidResult, fit_phugoid
    from fqcheck.loes.report import fit_report
    from fqcheck.loes.result import CostConvention, FitResult, ParamResult, ResponseFit

_LAZY = {
    "convention": "fqcheck.loes.cost",
    "cost_frequencies": "fqcheck.loes.cost",
    "cramer_rao": "fqcheck.loes.crb",
    "fisher_information": "fqcheck.loes.crb",
    "record_lines": "fqcheck.loes.crb",
    "fit": "fqcheck.loes.fitting",
    "FORMS": "fqcheck.loes.forms",
    "Form": "fqcheck.loes.forms",
    "custom_form": "fqcheck.loes.forms",
    "get_form": "fqcheck.loes.forms",
    "mismatch": "fqcheck.loes.mismatch",
    "PhugoidResult": "fqcheck.loes.phugoid",
    "fit_phugoid": "fqcheck.loes.phugoid",
    "fit_report": "fqcheck.loes.report",
    "CostConvention": "fqcheck.loes.result",
    "FitResult": "fqcheck.loes.result",
    "ParamResult": "fqcheck.loes.result",
    "ResponseFit": "fqcheck.loes.result",
}

__all__ = [
    "FORMS",
    "CostConvention",
    "FitResult",
    "Form",
    "ParamResult",
    "PhugoidResult",
    "ResponseFit",
    "convention",
    "cost_frequencies",
    "cramer_rao",
    "custom_form",
    "fisher_information",
    "fit",
    "fit_phugoid",
    "fit_report",
    "get_form",
    "mismatch",
    "record_lines",
]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
