"""LOES stage: low-order equivalent system fits -> FitResult.

    from fqcheck.loes import fit, convention, fit_report
    res = fit([fr], "second_order", (0.3, 30))
"""

from fqcheck.loes.cost import convention
from fqcheck.loes.crb import cramer_rao, fisher_information, record_lines
from fqcheck.loes.fitting import fit
from fqcheck.loes.forms import FORMS, Form, custom_form, get_form
from fqcheck.loes.mismatch import mismatch
from fqcheck.loes.phugoid import PhugoidResult, fit_phugoid
from fqcheck.loes.report import fit_report
from fqcheck.loes.result import CostConvention, FitResult, ParamResult, ResponseFit

__all__ = [
    "FORMS",
    "CostConvention",
    "FitResult",
    "Form",
    "ParamResult",
    "PhugoidResult",
    "ResponseFit",
    "convention",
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
