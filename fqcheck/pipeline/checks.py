"""Stage 4, check: the flying-qualities criteria on fits and responses."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

import numpy as np

from fqcheck import criteria, freqresp, loes
from fqcheck.criteria.assess import assess, mismatch_with_errors
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.confidence import INCONCLUSIVE
from fqcheck.criteria.inputs import (
    CriterionInputs,
    FrequencyData,
    Mismatch,
    Options,
)
from fqcheck.criteria.setup import check_boundaries, check_options
from fqcheck.errors import FqcheckError
from fqcheck.pipeline.campaign import tell
from fqcheck.spec import Spec


def check_all(spec: Spec, responses: Mapping[str, freqresp.FrequencyResponse],
              fits: Mapping[str, loes.FitResult]) -> tuple[criteria.Verdict, ...]:
    """Every check of the spec, in order (:func:`check`)."""
    out = []
    for i, chk in enumerate(spec.checks):
        tell("check", chk.id, i, len(spec.checks))
        out.append(check(spec, responses, fits, i))
    return tuple(out)


def _condition_number(cond: Mapping[str, object], name: str) -> float | None:
    v = cond.get(name)
    return float(v) if isinstance(v, int | float) and not isinstance(v, bool) else None


def setup(spec: Spec, index: int) -> tuple[Options, BoundarySet]:
    """Check ``index``'s criterion options and boundary set (data-free: ``fqcheck validate``
    runs it too), errors located at ``checks[index]``."""
    chk, key = spec.checks[index], f"checks[{index}]"
    try:
        return (check_options(chk, spec.settings),
                check_boundaries(chk.boundaries, spec.settings))
    except FqcheckError as err:
        where = f"{key}.{err.key}" if err.key else key
        raise spec.error(err.message, where, err.hint, type(err)) from err


def _first_response_names(fit: loes.FitResult) -> dict[str, str]:
    """{name a criterion reads: parameter of the fit}: the parameters of its first response.
    In a simultaneous fit that is the shared denominator and ``<response>.<name>`` of the
    first response under its bare name (e.g. CAP's inv_T_theta2 of q in a q + nz fit)."""
    own = f"{fit.responses[0]}." if len(fit.responses) > 1 else None
    out: dict[str, str] = {}
    for n in fit.params:
        if own is not None and n.startswith(own):
            out[n[len(own):]] = n
        elif own is None or "." not in n:
            out[n] = n
    return out


def _first_response_params(fit: loes.FitResult) -> dict[str, tuple[float, float]]:
    """(value, stderr) of the parameters a criterion reads (``_first_response_names``)."""
    return {bare: (fit.params[n].value, fit.params[n].stderr)
            for bare, n in _first_response_names(fit).items()}


def parameter_covariance(fit: loes.FitResult) -> tuple[tuple[str, ...], np.ndarray]:
    """The covariance of the parameters a criterion reads, under the names it reads them:
    zero for a fixed one, the source's variance (uncorrelated) for one fixed from a
    reference, NaN for a free one without a standard error, the fit's correlations
    between the free ones."""
    bare_names = _first_response_names(fit)
    names = tuple(bare_names)
    params = [fit.params[bare_names[b]] for b in names]
    se = np.array([p.stderr if (not p.fixed or p.source) else 0.0 for p in params])
    cov = np.diag(se * se)
    order = list(fit.correlation_names)
    full = [bare_names[b] for b in names]
    for i, a in enumerate(full):
        for j, b in enumerate(full):
            if i != j and a in order and b in order and np.all(np.isfinite(se[[i, j]])):
                cov[i, j] = fit.correlation[order.index(a), order.index(b)] * se[i] * se[j]
    return names, cov


def check(spec: Spec, responses: Mapping[str, freqresp.FrequencyResponse],
          fits: Mapping[str, loes.FitResult], index: int) -> criteria.Verdict:
    """Check ``index`` of the spec: the criterion on its fit or response, assessed at
    ``settings.confidence`` (:func:`fqcheck.criteria.assess.assess`)."""
    chk = spec.checks[index]
    key = f"checks[{index}]"
    opts, bset = setup(spec, index)
    fit = fits.get(chk.fit) if chk.fit else None
    rid = fit.responses[0] if fit is not None else str(chk.response)
    fr = responses[rid]
    dataset = spec.responses[rid].dataset
    cond = spec.datasets[dataset].condition
    params = _first_response_params(fit) if fit is not None else {}
    mismatch: Mismatch | None = None
    if fit is not None and chk.criterion == "muad" and fit.converged:
        w, dg, dp = loes.mismatch(fit, fr, 0)
        eps = np.interp(np.log(w), np.log(fr.omega), fr.random_error) if w.size else w
        coh = np.interp(np.log(w), np.log(fr.omega), fr.coherence) if w.size else w
        lo, hi = fit.range
        grid = fr.omega[(fr.omega >= lo * (1 - 1e-12)) & (fr.omega <= hi * (1 + 1e-12))]
        mismatch = mismatch_with_errors(w, dg, dp, coh, eps, grid)
    output = "theta" if (spec.responses[rid].output or "").lower().startswith("theta") else "q"
    n_alpha = _condition_number(cond, "n_alpha")
    try:
        inputs = CriterionInputs(
            params=params,
            param_covariance=parameter_covariance(fit) if fit is not None else None,
            response=FrequencyData(fr.omega, fr.H, fr.coherence, output=output,
                                   random_error=fr.random_error),
            V_tas_mps=_condition_number(cond, "V_tas_mps"),
            n_alpha=n_alpha,
            mismatch=mismatch,
            subject=chk.subject,
            subject_kind="fit" if chk.fit else "response",
            label=str(cond.get("config", dataset)),
        )
    except FqcheckError as err:  # e.g. a negative V_tas_mps in the dataset's condition
        where = (f"datasets.{dataset}.condition.{err.key}" if err.key in ("V_tas_mps", "n_alpha")
                 else key)
        raise spec.error(err.message, where, err.hint, type(err)) from err
    required = True if chk.required is None else chk.required
    confidence = spec.settings.confidence
    if fit is not None and not fit.converged:
        reason = f"fit {fit.name!r} did not converge: {fit.message}"
        return criteria.Verdict(chk.id, chk.criterion, chk.subject, "fit", {}, passed=False,
                                evaluated=False, reason=reason, outcome=INCONCLUSIVE,
                                confidence=confidence, outcome_reason=f"not evaluated: {reason}",
                                resolve="a fit that converges", required=required)
    verdict = assess(chk.criterion, inputs, opts, bset, chk.id, confidence)
    return dataclasses.replace(verdict, required=required)
