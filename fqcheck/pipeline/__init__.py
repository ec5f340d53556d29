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
from collections.abc import Callable, Collection, Mapping
from pathlib import Path
from typing import Any, TypeVar

from fqcheck import loes
from fqcheck.criteria.registry import CRITERION_IDS
from fqcheck.data import Finding
from fqcheck.freqresp.blas import one_blas_thread
from fqcheck.pipeline import datasets, fits, responses
from fqcheck.pipeline.cache import NO_CACHE, StageCache, recorded_warnings
from fqcheck.pipeline.campaign import Data, Progress, freeze, progress_to, silent
from fqcheck.pipeline.checks import check_all
from fqcheck.pipeline.comparisons import compare_all
from fqcheck.pipeline.timing import check_timing
from fqcheck.report import atomic
from fqcheck.report.provenance import run_provenance
from fqcheck.report.results import Results
from fqcheck.report.writer import write_report
from fqcheck.spec import Spec, load_spec

FORMATS = ("pdf", "html", "json")

__all__ = ["FORMATS", "NO_CACHE", "Data", "Progress", "StageCache", "load", "run", "run_to"]


def load(spec_path: Path) -> Spec:
    """Load and validate a spec against the LOES forms and criteria this build knows."""
    known_forms = {name: form.param_names for name, form in loes.FORMS.items()}
    denominators = {name: form.denominator_params for name, form in loes.FORMS.items()}
    return load_spec(spec_path, known_forms=known_forms, known_criteria=CRITERION_IDS,
                     known_denominators=denominators)


def run_to(spec_path: Path, out_dir: Path, cache: StageCache = NO_CACHE,
           run_key: Mapping[str, object] | None = None, formats: Collection[str] = FORMATS,
           progress: Progress = silent) -> Results:
    """Run the campaign and replace ``out_dir`` with its report, atomically: ``formats``
    of report.pdf, report.html, results.json (the renderers load only when needed);
    ``run_key`` (what the report depends on, ``fqcheck.programme``) is written beside it
    as ``.fqcheck-run.json`` so that a programme re-run can tell the report is current."""
    atomic.check_output_dir(out_dir)
    results = run(load(spec_path), cache, progress)
    with atomic.atomic_directory(out_dir) as tmp:
        write_report(results, tmp, formats=formats, progress=progress)
        if run_key is not None:
            (tmp / ".fqcheck-run.json").write_text(json.dumps(run_key, sort_keys=True) + "\n")
    return results


def run(spec: Spec, cache: StageCache = NO_CACHE, progress: Progress = silent) -> Results:
    """Every stage of the campaign in order; returns the frozen Results. With a ``cache``
    the responses and fits whose inputs did not change are read, not computed.

    A warning a stage raises (numpy's RuntimeWarnings, a library's UserWarning) becomes a
    finding of that stage in the report (``numerics``), never a raw stderr line (a result
    whose computation warned is never cached, so its finding comes back on every run).

    BLAS runs on one thread throughout (``freqresp.blas``): the results do not depend on the
    machine's cores. ``progress(stage, item, done, total)`` is told before each item of a
    stage (the CLI's display); it sees the work, never changes it.
    """
    provenance = run_provenance(spec.path)
    with one_blas_thread(), progress_to(progress):
        return _run(spec, cache, provenance)


def _run(spec: Spec, cache: StageCache, provenance: Mapping[str, str]) -> Results:
    warned: list[Finding] = []
    data = _stage(warned, "datasets", "reading the data", datasets.load, spec)
    phugoids = _stage(warned, "phugoid", "identifying the phugoid",
                      datasets.identify_phugoids, spec, data)
    frs = _stage(warned, "responses", "identifying the responses", responses.identify, spec,
                 data, cache)
    fitted = _stage(warned, "fits", "fitting the LOES", fits.fit, spec, frs, phugoids, cache)
    findings = _stage(warned, "responses", "assessing the data", responses.quality_findings,
                      spec, data, frs)
    timing, timing_findings = _stage(warned, "timing_checks", "checking the timing",
                                     check_timing, spec, data)
    checks = _stage(warned, "checks", "evaluating the criteria", check_all, spec, frs, fitted)
    comparisons = _stage(warned, "comparisons", "comparing", compare_all, spec, frs, fitted,
                         checks)
    return freeze(spec, data, frs, fitted, tuple(findings) + tuple(timing_findings)
                  + tuple(warned), timing, checks, comparisons, provenance)


T = TypeVar("T")


def _stage(warned: list[Finding], section: str, doing: str, step: Callable[..., T],
           *args: Any) -> T:
    """``step(*args)``, its warnings recorded in ``warned`` as findings of ``section`` (one
    per distinct warning)."""
    with recorded_warnings() as caught:
        out = step(*args)
    seen: set[tuple[str, str]] = set()
    for w in caught:
        where = f"{_short_path(w.filename)}:{w.lineno}"
        text = " ".join(str(w.message).split())
        if (text, where) in seen:
            continue
        seen.add((text, where))
        warned.append(Finding(section, "numerics", "warning",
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
