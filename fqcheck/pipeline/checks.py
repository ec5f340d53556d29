"""Stage 4, check: the flying-qualities criteria on fits and responses."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

import numpy as np

from fqcheck import criteria, freqresp, loes
from fqcheck.criteria.assess import assess, mismatch_with_errors
from fqcheck.criteria.boundaries import BoundarySet, edition_sets, load_boundaries
from fqcheck.criteria.confidence import INCONCLUSIVE
from fqcheck.criteria.inputs import (
    FLIGHT_PHASES,
    CriterionInputs,
    FrequencyData,
    Mismatch,
    Options,
)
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


def _boundaries(spec: Spec, chosen: str | Mapping[str, object] | None, key: str) -> BoundarySet:
    chosen = spec.settings.boundaries if chosen is None else chosen
    sets = edition_sets(spec.settings.standard)
    try:
        if isinstance(chosen, str):
            names = list(sets) + ([chosen] if chosen not in sets else [])
            return load_boundaries(names)
        return load_boundaries(sets, overrides=chosen)
    except FqcheckError as err:
        where = f"{key}.{err.key}" if err.key and not isinstance(chosen, str) else key
        raise spec.error(err.message, where, err.hint, type(err)) from err


def _condition_number(cond: Mapping[str, object], name: str) -> float | None:
    v = cond.get(name)
    return float(v) if isinstance(v, int | float) and not isinstance(v, bool) else None


def _option_ok(name: str, value: object) -> bool:
    try:
        Options.from_mapping({name: value})
    except (FqcheckError, TypeError, ValueError):
        return False
    return True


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
    # the check's flight phase, else the settings' when the check keeps the settings' category
    phase = chk.flight_phase or (spec.settings.flight_phase if chk.category in (
        None, spec.settings.category) else None)
    try:
        opts = Options.from_mapping({
            "category": chk.category or (FLIGHT_PHASES[phase] if phase else None)
            or spec.settings.category,
            "flight_phase": phase,
            "aircraft_class": chk.aircraft_class or spec.settings.aircraft_class,
            "required_level": chk.required_level or spec.settings.required_level,
            "coherence_threshold": spec.settings.coherence_threshold,
            "standard": spec.settings.standard,
            **chk.options,
        })
    except FqcheckError as err:
        raise spec.error(err.message, f"{key}.options.{err.key}" if err.key else key,
                         err.hint) from err
    except (TypeError, ValueError) as exc:  # e.g. a word where an option wants a number
        bad = next((k for k, v in chk.options.items() if not _option_ok(k, v)), None)
        raise spec.error(f"bad value for criterion option {bad!r} ({exc})" if bad else
                         f"bad criterion options ({exc})",
                         f"{key}.options.{bad}" if bad else f"{key}.options",
                         "docs/criteria.md lists the options and their types") from None
    bset = _boundaries(spec, chk.boundaries, f"{key}.boundaries")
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
