"""The whole campaign, top to bottom: spec -> data -> freqresp -> loes -> criteria -> compare.

``run(spec) -> Results`` is the only place that knows every stage; ``run_to`` adds
the report, written atomically. Bad input found on the way (a missing column, a
fit range with no coherent point) is a located ``FqcheckError`` raised before
anything is written; a failed criterion or comparison is a result.

One module per stage, each a verb on the working state (``campaign.Campaign``):
``datasets.load_datasets`` (and ``identify_phugoids``), ``responses.identify_responses``
(and ``quality_findings``), ``fits.fit_all``, ``timing.check_timing``, ``checks.check_all``,
``comparisons.compare_all``; ``campaign.freeze`` makes the Results.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from fqcheck import loes
from fqcheck.criteria.registry import CRITERION_IDS
from fqcheck.data import Finding
from fqcheck.pipeline.campaign import Campaign, freeze
from fqcheck.pipeline.checks import check_all
from fqcheck.pipeline.comparisons import compare_all
from fqcheck.pipeline.datasets import identify_phugoids, load_datasets
from fqcheck.pipeline.fits import fit_all
from fqcheck.pipeline.responses import identify_responses, quality_findings
from fqcheck.pipeline.timing import check_timing
from fqcheck.report import atomic
from fqcheck.report.results import Results
from fqcheck.report.writer import write_report
from fqcheck.spec import Spec, load_spec

__all__ = ["Campaign", "load", "run", "run_to"]


def load(spec_path: Path) -> Spec:
    """Load and validate a spec against the LOES forms and criteria this build knows."""
    known_forms = {name: form.param_names for name, form in loes.FORMS.items()}
    return load_spec(spec_path, known_forms=known_forms, known_criteria=CRITERION_IDS)


def run_to(spec_path: Path, out_dir: Path) -> Results:
    """Run the campaign and replace ``out_dir`` with its report, atomically."""
    atomic.check_output_dir(out_dir)
    results = run(load(spec_path))
    with atomic.atomic_directory(out_dir) as tmp:
        write_report(results, tmp)
    return results


def run(spec: Spec) -> Results:
    """Every stage of the campaign in order; returns the frozen Results.

    A warning a stage raises (numpy's RuntimeWarnings, a library's UserWarning) becomes a
    finding of that stage in the report (``numerical_warning``), never a raw stderr line.
    """
    c = Campaign(spec, {}, {}, {}, {}, {}, [])
    inputs = _stage(c, "datasets", "reading the data", load_datasets)
    _stage(c, "phugoid", "identifying the phugoid", identify_phugoids)
    _stage(c, "responses", "identifying the responses", identify_responses)
    _stage(c, "fits", "fitting the LOES", fit_all)
    _stage(c, "responses", "assessing the data", quality_findings)
    _stage(c, "timing_checks", "checking the timing", check_timing)
    checks = _stage(c, "checks", "evaluating the criteria", check_all)
    comparisons = _stage(c, "comparisons", "comparing", compare_all)
    return freeze(c, inputs, checks, comparisons)


T = TypeVar("T")


def _stage(c: Campaign, section: str, doing: str, step: Callable[[Campaign], T]) -> T:
    """``step(c)``, its warnings recorded as findings of ``section`` (one per distinct
    warning)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RuntimeWarning)
        warnings.simplefilter("always", UserWarning)
        out = step(c)
    seen: set[tuple[str, str]] = set()
    for w in caught:
        where = f"{_short_path(w.filename)}:{w.lineno}"
        text = " ".join(str(w.message).split())
        if (text, where) in seen:
            continue
        seen.add((text, where))
        c.findings.append(Finding(section, "numerical_warning", "warning",
                                  f"{w.category.__name__} while {doing}: {text} ({where}); "
                                  "the results of this stage may not be trustworthy"))
    return out


def _short_path(filename: str) -> str:
    """A warning's source file from its package on (``scipy/optimize/_lsq/common.py``)."""
    parts = Path(filename).parts
    for anchor in ("site-packages", "dist-packages"):
        if anchor in parts:
            return "/".join(parts[parts.index(anchor) + 1:])
    if "fqcheck" in parts:
        return "/".join(parts[len(parts) - 1 - parts[::-1].index("fqcheck"):])
    return Path(filename).name
