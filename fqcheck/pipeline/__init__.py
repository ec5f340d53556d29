"""The whole campaign, top to bottom: spec -> data -> freqresp -> loes -> criteria -> compare.

``run(spec) -> Results`` is the only place that knows every stage; ``run_to`` adds
the report, written atomically. Bad input found on the way (a missing column, a
fit range with no coherent point) is a located ``FqcheckError`` raised before
anything is written; a failed criterion or comparison is a result.

One module per stage, each a pure function of the spec and the frozen results of the
stages before it, returning its own frozen result: ``datasets.load`` (-> Data) and
``datasets.identify_phugoids``, ``responses.identify`` and ``responses.quality_findings``,
``fits.fit``, ``timing.check_timing``, ``checks.check_all``, ``comparisons.compare_all``;
``campaign.freeze`` makes the Results. Nothing a stage is given is changed, so a stage's
result depends only on its inputs (the cache, ``pipeline.cache``, keys it on them).
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

from fqcheck import loes
from fqcheck.criteria.registry import CRITERION_IDS
from fqcheck.freqresp.blas import one_blas_thread
from fqcheck.pipeline import datasets, fits, responses
from fqcheck.pipeline.cache import NO_CACHE, StageCache
from fqcheck.pipeline.campaign import Data, freeze
from fqcheck.pipeline.checks import check_all
from fqcheck.pipeline.comparisons import compare_all
from fqcheck.pipeline.timing import check_timing
from fqcheck.report import atomic
from fqcheck.report.results import Results
from fqcheck.report.writer import write_report
from fqcheck.spec import Spec, load_spec

__all__ = ["NO_CACHE", "Data", "StageCache", "load", "run", "run_to"]


def load(spec_path: Path) -> Spec:
    """Load and validate a spec against the LOES forms and criteria this build knows."""
    known_forms = {name: form.param_names for name, form in loes.FORMS.items()}
    return load_spec(spec_path, known_forms=known_forms, known_criteria=CRITERION_IDS)


def run_to(spec_path: Path, out_dir: Path, cache: StageCache = NO_CACHE,
           run_key: Mapping[str, object] | None = None) -> Results:
    """Run the campaign and replace ``out_dir`` with its report, atomically; ``run_key``
    (what the report depends on, ``fqcheck.programme``) is written beside it as
    ``.fqcheck-run.json`` so that a programme re-run can tell the report is current."""
    atomic.check_output_dir(out_dir)
    results = run(load(spec_path), cache)
    with atomic.atomic_directory(out_dir) as tmp:
        write_report(results, tmp)
        if run_key is not None:
            (tmp / ".fqcheck-run.json").write_text(json.dumps(run_key, sort_keys=True) + "\n")
    return results


def run(spec: Spec, cache: StageCache = NO_CACHE) -> Results:
    """Every stage of the campaign in order; returns the frozen Results. With a ``cache``
    the responses and fits whose inputs did not change are read, not computed.

    BLAS runs on one thread throughout (``freqresp.blas``): the results do not depend on the
    machine's cores.
    """
    with one_blas_thread():
        return _run(spec, cache)


def _run(spec: Spec, cache: StageCache) -> Results:
    data = datasets.load(spec)
    phugoids = datasets.identify_phugoids(spec, data)
    frs = responses.identify(spec, data, cache)
    fitted = fits.fit(spec, frs, phugoids, cache)
    findings = responses.quality_findings(spec, data, frs)
    timing, timing_findings = check_timing(spec, data)
    checks = check_all(spec, frs, fitted)
    comparisons = compare_all(spec, frs, fitted, checks)
    return freeze(spec, data, frs, fitted, findings + timing_findings, timing, checks,
                  comparisons)
