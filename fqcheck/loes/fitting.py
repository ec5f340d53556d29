"""LOES fit: deterministic multi-start global search with least-squares polish.

``fit(responses, form, fit_range, fixed, bounds, initial, convention, ...)`` matches
one form to one frequency response, or several forms sharing one denominator to
several responses (seed: q and nz with Eqs. 4 and 5) and returns a ``FitResult``.

Search (never presents a local minimum found from one start as the answer; ``n_samples=0``
polishes the data/user start alone, for a refit from a known solution):

1. ``n_samples`` scrambled-Sobol points (fixed seed) in the optimizer variables of the
   free parameters other than gains and delays (ln for frequencies and inverse time
   constants, linear for zeta; boxes in ``params``), plus a start from the data
   (omega at the steepest phase descent, zeta = -1 / (dphi/d ln omega) there) and the
   user's ``initial`` values.  For every point the best gain and delay of each
   response are solved in closed form (gain: weighted mean dB difference; delay:
   linear least squares of the phase for each 360 deg branch and gain sign).
2. The best points (half by cost, half spread over the best quarter) are polished
   with ``scipy.optimize.least_squares`` (trf, analytic Jacobian) on
   r = [sqrt(w) dG, sqrt(w K) dphi].
3. Solutions are labelled canonically (exchangeable factors ascending, see
   ``forms``) and clustered: the best basin holds the solutions within 1e-6
   relative (1e-8 absolute) in cost and 1 % in parameters of the best.  When the
   best *other* basin (parameters more than 5 % away) costs within 5 % (or 0.01) of
   the best, the fit is flagged ``ill_posed``.

Simultaneous fits: denominator parameters are shared by name, and so are the names in
``share`` (e.g. ``("tau",)``: one delay for responses recorded synchronously); gain,
numerator and delay parameters are otherwise per response, named ``<label>.<name>``
(label: the response's
``name`` when those are distinct and non-empty, else its index ``0``, ``1``, ... or
``labels`` given explicitly).  A key in ``fixed``/``bounds``/``initial`` is a full
name, or a bare per-response name (``tau``) meaning that parameter of every response.

Set-up and residuals: ``problem``; standard errors, warnings and the result: ``assemble``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from scipy.optimize import least_squares
from scipy.stats import qmc

from fqcheck.errors import FitError
from fqcheck.freqresp.blas import one_blas_thread
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.assemble import assemble
from fqcheck.loes.forms import Form
from fqcheck.loes.problem import (
    Problem,
    Solution,
    as_forms,
    build,
    data_start,
    labels_of,
    solve_gain_delay,
)
from fqcheck.loes.result import CostConvention, FitResult

BASIN_PARAM_TOL = 0.01
OTHER_BASIN_DIST = 0.05
ILL_POSED_REL = 0.05
ILL_POSED_ABS = 0.01
N_FINAL = 4  # stage-1 solutions polished to convergence
ABANDON_COST = 10.0  # a crawling start this many times the best cost ...
ABANDON_PROGRESS = 0.2  # ... that fell less than this fraction in a segment stops


def _canonical(prob: Problem, values: dict[str, float]) -> dict[str, float]:
    """Relabel exchangeable factors (all of whose parameters are free) ascending."""
    v = dict(values)
    done: set[tuple[str, ...]] = set()
    for i, form in enumerate(prob.forms):
        for group in form.exchangeable_groups():
            fulls = [tuple(prob.maps[i][p] for p in f.params) for f in group]
            key = tuple(n for t in fulls for n in t)
            if key in done:
                continue
            done.add(key)
            free = [t for t in fulls if all(prob.params[n].vary for n in t)]
            if len(free) < 2:
                continue
            order = sorted(free, key=lambda t: v[t[-1]])  # real: a; quadratic: omega
            vals = [tuple(v[n] for n in t) for t in order]
            for slot, val in zip(free, vals, strict=True):
                for n, x in zip(slot, val, strict=True):
                    v[n] = x
    return v


def _distance(prob: Problem, a: Mapping[str, float], b: Mapping[str, float]) -> float:
    d = 0.0
    for n in prob.free:
        p = prob.params[n]
        if p.mode in ("log", "neglog", "logabs"):
            if np.sign(a[n]) != np.sign(b[n]):
                return np.inf
            d = max(d, abs(np.log(abs(a[n])) - np.log(abs(b[n]))))
        else:
            lo, hi = p.sample_box(prob.fit_range)
            d = max(d, abs(a[n] - b[n]) / max(hi - lo, 1e-6))
    return d


def _polish(prob: Problem, start: Mapping[str, float], max_nfev: int) -> Solution:
    free = [prob.params[n] for n in prob.free]
    signs = np.array([np.sign(start[p.name]) or 1.0 for p in free])
    lb = np.array([p.x_bounds()[0] for p in free])
    ub = np.array([p.x_bounds()[1] for p in free])
    x0 = np.array([p.to_x(start[p.name]) for p in free])
    span = np.where(np.isfinite(ub - lb), ub - lb, 1.0)
    x0 = np.clip(x0, lb + 1e-9 * span, ub - 1e-9 * span)
    base = {n: p.value for n, p in prob.params.items() if not p.vary}

    def vals(x: np.ndarray) -> dict[str, float]:
        v = dict(base)
        for p, xi, s in zip(free, x, signs, strict=True):
            v[p.name] = float(p.from_x(xi, s))
        return v

    def fun(x: np.ndarray) -> np.ndarray:
        return prob.residual(vals(x))

    def jac(x: np.ndarray) -> np.ndarray:
        v = vals(x)
        scale = np.array([p.dv_dx(v[p.name]) for p in free])
        return prob.jacobian(v) * scale

    try:
        res = least_squares(fun, x0, jac=jac, bounds=(lb, ub), method="trf", x_scale=1.0,
                            ftol=1e-12, xtol=1e-12, gtol=1e-12, max_nfev=max_nfev)
    except (ValueError, FloatingPointError, np.linalg.LinAlgError) as e:
        return Solution(np.inf, vals(x0), -1, f"least_squares failed: {e}")
    v = _canonical(prob, vals(res.x))
    r = prob.residual(v)
    cost = float(r @ r) if np.all(np.isfinite(r)) else np.inf
    return Solution(cost, v, int(res.status), str(res.message))


def _stage_one(prob: Problem, start: Mapping[str, float], nfree: int, best: float
               ) -> Solution:
    """A start polished on stage 1's budget of 25 (n_free + 1) evaluations, in segments of
    6 (n_free + 1): a start still unconverged after a segment, costing over
    ``ABANDON_COST`` times the best converged so far and less than ``ABANDON_PROGRESS``
    below its cost a segment earlier, is left where it is. Such starts crawl along a
    bound at hundreds of times the best cost and took most of a fit's time (717_column,
    all seven campaigns: none of them came within 80x of the best)."""
    segment = 6 * (nfree + 1)
    left = 25 * (nfree + 1)
    sol = _polish(prob, start, min(segment, left))
    left -= segment
    while sol.status == 0 and np.isfinite(sol.cost) and left > 0:
        before = sol.cost
        sol = _polish(prob, sol.values, min(segment, left))
        left -= segment
        if (sol.status == 0 and sol.cost > ABANDON_COST * best
                and sol.cost > (1.0 - ABANDON_PROGRESS) * before):
            break
    return sol


def _candidates(prob: Problem, n_samples: int, seed: int) -> tuple[list[dict[str, float]],
                                                                    np.ndarray]:
    """Sobol candidates (+ data and user starts first) with closed-form gain and delay,
    and their costs."""
    sampled = [prob.params[n] for n in prob.free
               if prob.params[n].kind not in ("gain", "delay")]
    rows: list[dict[str, float]] = []
    data = data_start(prob)
    user = {n: p.initial for n, p in prob.params.items() if p.initial is not None and p.vary}
    centre = {p.name: float(p.from_x(float(np.mean(p.sample_box(prob.fit_range)))))
              for p in sampled}
    rows.append({**centre, **data, **{n: v for n, v in user.items() if n in centre}})
    if sampled and n_samples > 0:
        u = qmc.Sobol(len(sampled), scramble=True, seed=seed).random(n_samples)
        boxes = np.array([p.sample_box(prob.fit_range) for p in sampled])
        xs = boxes[:, 0] + u * (boxes[:, 1] - boxes[:, 0])
        for x in xs:
            rows.append({p.name: float(p.from_x(xi)) for p, xi in zip(sampled, x, strict=True)})
    n = len(rows)
    values: dict[str, np.ndarray] = {}
    for name, p in prob.params.items():
        if not p.vary:
            values[name] = np.full((n, 1), p.value)
        elif p.kind in ("gain", "delay"):
            values[name] = np.full((n, 1), 1.0 if p.kind == "gain" else 0.0)
        else:
            values[name] = np.array([[r[name]] for r in rows])
    solve_gain_delay(prob, values)
    # user initial gain/delay override the closed form in the first (data/user) row
    for name, v in user.items():
        values[name][0, 0] = v
    r = prob.residual(values)
    cost = np.sum(r**2, axis=-1)
    cands = [{name: float(values[name][k, 0]) for name in prob.params} for k in range(n)]
    return cands, np.where(np.isfinite(cost), cost, np.inf)


def fit(
    responses: Sequence[FrequencyResponse] | FrequencyResponse,
    form: str | Form | Sequence[str | Form],
    fit_range: tuple[float, float],
    fixed: Mapping[str, float] | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    initial: Mapping[str, float] | None = None,
    convention: CostConvention | None = None,
    coherence_threshold: float = 0.6,
    name: str = "",
    *,
    labels: Sequence[str] | None = None,
    n_samples: int | None = None,
    n_polish: int | None = None,
    seed: int = 0,
    share: Sequence[str] = (),
) -> FitResult:
    """Fit ``form`` (one, or one per response sharing a denominator) to ``responses``
    over ``fit_range`` (rad/s).  See the module docstring for the method.  BLAS runs on
    one thread (``freqresp.blas``): the same fit on any machine, pool or notebook."""
    with one_blas_thread():
        return _fit(responses, form, fit_range, fixed, bounds, initial, convention,
                    coherence_threshold, name, labels, n_samples, n_polish, seed, share)


def _fit(
    responses: Sequence[FrequencyResponse] | FrequencyResponse,
    form: str | Form | Sequence[str | Form],
    fit_range: tuple[float, float],
    fixed: Mapping[str, float] | None,
    bounds: Mapping[str, tuple[float, float]] | None,
    initial: Mapping[str, float] | None,
    convention: CostConvention | None,
    coherence_threshold: float,
    name: str,
    labels: Sequence[str] | None,
    n_samples: int | None,
    n_polish: int | None,
    seed: int,
    share: Sequence[str],
) -> FitResult:
    if isinstance(responses, FrequencyResponse):
        responses = [responses]
    responses = list(responses)
    if not responses:
        raise FitError("no response to fit", key="responses")
    conv = convention if convention is not None else CostConvention()
    forms = as_forms(form, len(responses))
    labs = labels_of(responses, labels)
    prob = build(responses, forms, labs, fit_range, conv, coherence_threshold,
                  fixed or {}, bounds or {}, initial or {}, share)
    nfree = len(prob.free)
    n_samp = n_samples if n_samples is not None else int(
        2 ** np.ceil(np.log2(min(2048, max(128, 48 * nfree)))))
    n_pol = n_polish if n_polish is not None else int(min(40, max(8, 3 * nfree)))
    warnings: list[str] = []
    if nfree == 0:
        sols = [Solution(float(np.sum(prob.residual(
            {n: p.value for n, p in prob.params.items()}) ** 2)),
            {n: p.value for n, p in prob.params.items()}, 1, "all parameters fixed")]
    else:
        cands, costs = _candidates(prob, n_samp, seed)
        order = np.argsort(costs[1:], kind="stable") + 1
        half = max(1, n_pol // 2)
        picks = [0, *order[:half].tolist()]
        quarter = order[half:max(half + 1, len(order) // 4)]
        if len(quarter):
            picks += quarter[np.linspace(0, len(quarter) - 1, n_pol - half).astype(int)].tolist()
        picks = list(dict.fromkeys(picks))
        # Stage 1: every pick on a short budget; stage 2: the best few to convergence.
        sols = []
        best = np.inf
        for k in picks:
            sol = _stage_one(prob, cands[k], nfree, best)
            if sol.status > 0:
                best = min(best, sol.cost)
            sols.append(sol)
        sols.sort(key=lambda s: s.cost)
        for j in range(min(N_FINAL, len(sols))):
            if sols[j].status == 0 and np.isfinite(sols[j].cost):
                sols[j] = _polish(prob, sols[j].values, 80 * (nfree + 1))
    return _result(prob, sols, name, forms, coherence_threshold, warnings)


def _result(prob: Problem, sols: list[Solution], name: str, forms: list[Form],
            threshold: float, warnings: list[str]) -> FitResult:
    ok = [s for s in sols if np.isfinite(s.cost)]
    form_name = "+".join(f.name for f in forms)
    if not ok:
        msg = "; ".join(sorted({s.message for s in sols})) or "optimizer failed"
        best = sols[0]
        return assemble(prob, best, name, form_name, threshold, converged=False,
                         message=f"no start converged: {msg}", n_starts=len(sols),
                         n_best=0, ill=False, warnings=warnings)
    ok.sort(key=lambda s: s.cost)
    best = ok[0]
    ctol = max(1e-6 * best.cost, 1e-8)
    n_best = sum(1 for s in ok if s.cost - best.cost <= ctol
                 and _distance(prob, s.values, best.values) <= BASIN_PARAM_TOL)
    others = [s for s in ok if _distance(prob, s.values, best.values) > OTHER_BASIN_DIST]
    ill = bool(others) and others[0].cost - best.cost <= max(ILL_POSED_REL * best.cost,
                                                             ILL_POSED_ABS)
    if ill:
        o = others[0]
        diff = ", ".join(f"{n} {best.values[n]:.4g} vs {o.values[n]:.4g}" for n in prob.free
                         if _distance_one(prob, n, best.values[n], o.values[n])
                         > OTHER_BASIN_DIST)
        warnings.append(f"ill-posed: another minimum costs {o.cost:.4g} against the best "
                        f"{best.cost:.4g} with different parameters ({diff}); fix a root "
                        "or add a response")
    converged = best.status > 0
    msg = f"best of {len(sols)} polished starts: {best.message}"
    return assemble(prob, best, name, form_name, threshold, converged=converged, message=msg,
                     n_starts=len(sols), n_best=n_best, ill=ill, warnings=warnings)


def _distance_one(prob: Problem, n: str, a: float, b: float) -> float:
    return _distance(_OneProb(prob, n), {n: a}, {n: b})  # type: ignore[arg-type]


class _OneProb:
    def __init__(self, prob: Problem, n: str) -> None:
        self.free = [n]
        self.params = prob.params
        self.fit_range = prob.fit_range


