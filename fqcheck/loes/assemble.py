"""A polished solution -> FitResult: standard errors, correlations, warnings, rating.

Uncertainty (free parameters p, J = dr/dp at the optimum, SVD J = U S V^T):
  random error known at every point of the objective (eps_r > 0): sigma_G = 8.686 eps_r dB,
  sigma_phi = 57.3 eps_r deg, Sigma_r = S D R D S per response (S the residual weights,
  D = diag(sigma), R the correlation of the estimate's errors along omega,
  ``cost.error_correlation``; gain and phase errors independent),
      cov = (J^T J)^-1 J^T Sigma_r J (J^T J)^-1      (sandwich of the weighted LS estimator)
  otherwise:  cov = s^2 (J^T J)^-1,  s^2 = C / (m - n_free).
What it covers: the random error of the frequency response (the composite's eps_r, which on
a low-noise record also holds the leakage that lowers the coherence) propagated through the
fit, its correlation between neighbouring points included. The estimator's biases are
removed at their source rather than covered (the taper-slope correction of the composite,
the fit's model of the spectral kernel, ``smoothing``); ``benchmarks/loes_accuracy.py``
measures the coverage.
Warnings: a parameter at a bound, |rho| > 0.95, right-half-plane poles or zeros, a
negative delay, cost points dropped outside the coherent data, no convergence.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from fqcheck.loes.cost import branch_offset, residuals
from fqcheck.loes.factors import Quadratic, RealRoot
from fqcheck.loes.forms import Form
from fqcheck.loes.problem import Problem, Solution
from fqcheck.loes.result import FitResult, ParamResult, ResponseFit

CORR_LIMIT = 0.95


def residual_covariance(prob: Problem) -> np.ndarray | None:
    """Covariance of the objective's residuals from the random error (None where it is
    not known at every point): S D R D S per response, S the residual weights,
    D = diag(sigma), R the errors' correlation along omega (``cost.error_correlation``),
    gain and phase errors independent."""
    blocks = []
    for m in prob.measured:
        sg, sp = m.sigma_gain_db, m.sigma_phase_deg
        if not (np.all(np.isfinite(sg)) and np.all(sg > 0)):
            return None
        R = np.eye(len(m.omega)) if m.correlation is None else m.correlation
        sw = np.sqrt(m.weight)
        k = prob.conv.K if m.phase_weight is None else m.phase_weight
        dg, dp = sw * sg, np.sqrt(k) * sw * sp
        n = len(m.omega)
        blk = np.zeros((2 * n, 2 * n))
        blk[:n, :n] = R * np.outer(dg, dg)
        blk[n:, n:] = R * np.outer(dp, dp)
        blocks.append(blk)
    size = sum(b.shape[0] for b in blocks)
    out = np.zeros((size, size))
    at = 0
    for b in blocks:
        out[at:at + b.shape[0], at:at + b.shape[0]] = b
        at += b.shape[0]
    return out


def covariance(prob: Problem, values: dict[str, float], cost: float
                ) -> tuple[np.ndarray, str, list[str]]:
    notes: list[str] = []
    J = prob.jacobian(values)
    m, n = J.shape
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    if s.size == 0 or s[0] == 0:
        return np.full((n, n), np.nan), "none", ["no parameter affects the cost"]
    tiny = s < s[0] * 1e-10
    if np.any(tiny):
        notes.append("Jacobian nearly singular: some free parameters are not identifiable "
                     "from these data (standard errors infinite)")
    sinv = np.where(tiny, np.inf, 1.0 / np.where(tiny, 1.0, s))
    with np.errstate(invalid="ignore"):
        A = Vt.T * sinv  # (J^T J)^-1 = A A^T;  (J^T J)^-1 J^T = A U^T
    sigma_r = residual_covariance(prob)
    with np.errstate(invalid="ignore"):
        if sigma_r is not None:
            C = A @ U.T  # (J^T J)^-1 J^T
            M = C @ sigma_r @ C.T
            basis = "random error"
        else:
            dof = m - n
            s2 = cost / dof if dof > 0 else np.nan
            M = s2 * (A @ A.T)
            basis = "residual variance"
    return M, basis, notes


def assemble(prob: Problem, sol: Solution, name: str, form_name: str, threshold: float,
              *, converged: bool, message: str, n_starts: int, n_best: int, ill: bool,
              warnings: list[str]) -> FitResult:
    values = sol.values
    notes = list(warnings)
    free = prob.free
    if free and converged and np.isfinite(sol.cost):
        cov, basis, cnotes = covariance(prob, values, sol.cost)
        notes += cnotes
        with np.errstate(invalid="ignore", divide="ignore"):
            se = np.sqrt(np.diag(cov))
            corr = cov / np.outer(se, se)
        message += f"; standard errors from the {basis}"
    else:
        basis = ""
        se = np.full(len(free), np.nan)
        corr = np.full((len(free), len(free)), np.nan)
    stderr = dict(zip(free, se, strict=True))
    params: dict[str, ParamResult] = {}
    for n, p in prob.params.items():
        v = float(values[n])
        at_b = False
        if p.vary:
            for bnd, side in ((p.min, "lower"), (p.max, "upper")):
                if np.isfinite(bnd) and abs(v - bnd) <= 1e-6 * max(abs(bnd), 1.0) + 1e-12 * abs(v):
                    at_b = True
                    notes.append(f"{n} = {v:.6g} is at its {side} bound {bnd:g}: the optimum "
                                 "lies outside the allowed range")
        params[n] = ParamResult(n, v, not p.vary, float(stderr.get(n, np.nan)), p.min, p.max,
                                at_b, p.units)
    for a in range(len(free)):
        for b in range(a + 1, len(free)):
            rho = corr[a, b]
            if np.isfinite(rho) and abs(rho) > CORR_LIMIT:
                notes.append(f"{free[a]} and {free[b]} are highly correlated (rho = {rho:+.3f}): "
                             "the data barely separate them")
    notes += physics_notes(prob, values)
    for mm in prob.rating_points:
        if mm.n_interpolated:
            notes.append(f"response {mm.label!r}: {mm.n_interpolated} of {len(mm.omega)} cost "
                         "points are not on the response's grid and were interpolated "
                         "between its points (identify with include=loes.cost_frequencies("
                         "range, convention) to fit the estimate itself, as fqcheck run does)")
        if mm.n_dropped:
            notes.append(f"response {mm.label!r}: {mm.n_dropped} of {prob.conv.n_points} cost "
                         "points lie outside the coherent data and were dropped")
    if not converged:
        notes.append(f"fit did not converge: {message}")
    per: list[ResponseFit] = []
    for i, mm in enumerate(prob.rating_points):
        g, ph = prob.model_gain_phase(i, mm, values)
        off = branch_offset(mm.phase_deg, ph)
        r = residuals(mm, prob.conv, g, ph)
        per.append(ResponseFit(mm.label, mm.omega, mm.gain_db, mm.phase_deg, g, ph - off,
                               float(r @ r)))
    ratings = [prob.conv.rating(rf.cost) for rf in per]
    rating = max(ratings, key=["good", "acceptable", "poor"].index)
    if not converged:
        rating = "poor"
    evaluate = LoesEvaluator(tuple(prob.forms), tuple(
        {k: float(v) for k, v in prob.values_for(i, values).items()}  # type: ignore[arg-type]
        for i in range(len(prob.forms))))

    return FitResult(
        name=name, form=form_name, responses=tuple(prob.labels), range=prob.fit_range,
        params=params, cost=float(sum(rf.cost for rf in per)), rating=rating,
        per_response=tuple(per), convention=prob.conv, evaluate=evaluate, converged=converged,
        message=message, n_starts=n_starts, n_best_basin=n_best, ill_posed=ill,
        correlation=np.asarray(corr), correlation_names=tuple(free),
        warnings=tuple(dict.fromkeys(notes)), coherence_threshold=threshold,
        stderr_basis=basis if basis in ("random error", "residual variance") else "",
    )


@dataclass(frozen=True)
class LoesEvaluator:
    """``evaluate(omega, i)``: the fitted LOES H(j omega) of the i-th response (a plain
    object, so a FitResult pickles into the cache and across processes)."""

    forms: tuple[Form, ...]
    values: tuple[dict[str, float], ...]

    def __call__(self, omega: np.ndarray, i: int = 0) -> np.ndarray:
        return self.forms[i].response(np.asarray(omega, float), self.values[i])


def physics_notes(prob: Problem, values: Mapping[str, float]) -> list[str]:
    out: list[str] = []
    for i, form in enumerate(prob.forms):
        mp = prob.maps[i]
        for poly, what in ((form.denominator, "pole"), (form.numerator, "zero")):
            if what == "zero" and form.rhp_zeros_expected:
                continue
            for f in poly:
                if isinstance(f, RealRoot) and values[mp[f.a]] < 0:
                    out.append(f"{mp[f.a]} = {values[mp[f.a]]:.4g} < 0: right-half-plane {what} "
                               f"at s = {-values[mp[f.a]]:+.4g}"
                               + (" (unstable)" if what == "pole" else ""))
                elif isinstance(f, Quadratic) and values[mp[f.zeta]] < 0:
                    out.append(f"{mp[f.zeta]} = {values[mp[f.zeta]]:.4g} < 0: right-half-plane "
                               f"{what}s" + (" (unstable oscillation)" if what == "pole" else ""))
        if form.delay is not None and values[mp[form.delay]] < 0:
            out.append(f"{mp[form.delay]} = {values[mp[form.delay]]:.4g} s < 0: a negative "
                       "delay is not physical")
    return list(dict.fromkeys(out))
