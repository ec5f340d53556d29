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

from collections.abc import Callable, Collection
from pathlib import Path

from fqcheck import loes
from fqcheck.criteria.registry import CRITERION_IDS
from fqcheck.pipeline.campaign import Campaign, freeze
from fqcheck.pipeline.checks import check_all
from fqcheck.pipeline.comparisons import compare_all
from fqcheck.pipeline.datasets import identify_phugoids, load_datasets
from fqcheck.pipeline.fits import fit_all
from fqcheck.pipeline.responses import identify_responses, quality_findings
from fqcheck.pipeline.timing import check_timing
from fqcheck.report import atomic
from fqcheck.report.provenance import run_provenance
from fqcheck.report.results import Results
from fqcheck.spec import Spec, load_spec

#: stage, item, done, total (``Campaign.progress``)
Progress = Callable[[str, str, int, int], None]
FORMATS = ("pdf", "html", "json")

__all__ = ["Campaign", "load", "run", "run_to"]


def load(spec_path: Path) -> Spec:
    """Load and validate a spec against the LOES forms and criteria this build knows."""
    known_forms = {name: form.param_names for name, form in loes.FORMS.items()}
    return load_spec(spec_path, known_forms=known_forms, known_criteria=CRITERION_IDS)


def run_to(spec_path: Path, out_dir: Path, formats: Collection[str] = FORMATS,
           progress: Progress | None = None) -> Results:
    """Run the campaign and replace ``out_dir`` with its report, atomically: ``formats``
    of report.pdf, report.html, results.json (the renderers load only when needed)."""
    from fqcheck.report.writer import write_report

    atomic.check_output_dir(out_dir)
    results = run(load(spec_path), progress)
    with atomic.atomic_directory(out_dir) as tmp:
        write_report(results, tmp, formats=formats, progress=progress)
    return results


def run(spec: Spec, progress: Progress | None = None) -> Results:
    """Every stage of the campaign in order; returns the frozen Results."""
    c = Campaign(spec, {}, {}, {}, {}, {}, [], provenance=run_provenance(spec.path))
    if progress is not None:
        c.progress = progress
    inputs = load_datasets(c)
    identify_phugoids(c)
    identify_responses(c)
    fit_all(c)
    quality_findings(c)
    check_timing(c)
    checks = check_all(c)
    comparisons = compare_all(c)
    return freeze(c, inputs, checks, comparisons)
