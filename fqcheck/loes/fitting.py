"""LOES fit: deterministic multi-start global search with least-squares polish.

``fit(responses, form, fit_range, fixed, bounds, initial, convention, ...)`` matches
one form to one frequency response, or several forms sharing one denominator to
several responses (seed: q and nz with Eqs. 4 and 5) and returns a ``FitResult``.

Search (never presents a local minimum found from one start as the answer):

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

Simultaneous fits: denominator parameters are shared by name; gain, numerator and
delay parameters are per response, named ``<label>.<name>`` (label: the response's
``name`` when those are distinct and non-empty, else its index ``0``, ``1``, ... or
``labels`` given explicitly).  A key in ``fixed``/``bounds``/``initial`` is a full
name, or a bare per-response name (``tau``) meaning that parameter of every response.

Uncertainty (free parameters p, J = dr/dp at the optimum):
  random error known at every cost point (eps_r > 0):  sigma_G = 8.686 eps_r dB,
  sigma_phi = 57.3 eps_r deg, Sigma_r = S diag(sigma^2) S with S the residual weights,
      cov = (J^T J)^-1 J^T Sigma_r J (J^T J)^-1      (sandwich of the weighted LS estimator)
  otherwise:  cov = s^2 (J^T J)^-1,  s^2 = C / (m - n_free).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares
from scipy.stats import qmc

from fqcheck.errors import FitError
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.cost import Measured, branch_offset, check_range, prepare
from fqcheck.loes.factors import Quadratic, RealRoot
from fqcheck.loes.forms import DEG, LN10_DB, Form, get_form, suggest
from fqcheck.loes.params import DEFAULT_BOUNDS, Parameter
from fqcheck.loes.result import CostConvention, FitResult, ParamResult, ResponseFit

BASIN_PARAM_TOL = 0.01
OTHER_BASIN_DIST = 0.05
ILL_POSED_REL = 0.05
ILL_POSED_ABS = 0.01
CORR_LIMIT = 0.95
N_FINAL = 4  # stage-1 solutions polished to convergence


@dataclass
class _Problem:
    forms: list[Form]
    labels: list[str]
    measured: list[Measured]
    conv: CostConvention
    params: dict[str, Parameter]
    maps: list[dict[str, str]]  # per response: form parameter name -> full name
    fit_range: tuple[float, float]
    free: list[str] = field(default_factory=list)

    def values_for(self, i: int, values: Mapping[str, object]) -> dict[str, object]:
        return {p: values[full] for p, full in self.maps[i].items()}

    def residual_parts(self, values: Mapping[str, object]) -> list[np.ndarray]:
        out = []
        for i, (form, m) in enumerate(zip(self.forms, self.measured, strict=True)):
            g, ph = form.gain_phase(m.omega, self.values_for(i, values))
            out.append(_residuals(m, self.conv, g, ph))
        return out

    def residual(self, values: Mapping[str, object]) -> np.ndarray:
        return np.concatenate(self.residual_parts(values), axis=-1)

    def jacobian(self, values: Mapping[str, float]) -> np.ndarray:
        """d r / d p for the free parameters, natural units (m x n_free)."""
        blocks = []
        col = {n: j for j, n in enumerate(self.free)}
        for i, (form, m) in enumerate(zip(self.forms, self.measured, strict=True)):
            d = form.dlog(m.omega, self.values_for(i, values))
            sw = np.sqrt(m.weight)
            blk = np.zeros((2 * len(m.omega), len(self.free)))
            for p, full in self.maps[i].items():
                if full in col:
                    blk[:, col[full]] = -np.concatenate(
                        [sw * LN10_DB * d[p].real, np.sqrt(self.conv.K) * sw * DEG * d[p].imag])
            blocks.append(blk)
        return np.vstack(blocks)


def _residuals(m: Measured, conv: CostConvention, g: np.ndarray, ph: np.ndarray) -> np.ndarray:
    dg = m.gain_db - g
    dp = m.phase_deg + branch_offset(m.phase_deg, ph) - ph
    sw = np.sqrt(m.weight)
    return np.concatenate([sw * dg, np.sqrt(conv.K) * sw * dp], axis=-1)


# --- set-up ---------------------------------------------------------------------------
def _as_forms(form: str | Form | Sequence[str | Form], n: int) -> list[Form]:
    if isinstance(form, str | Form):
        return [get_form(form)] * n
    forms = [get_form(f) for f in form]
    if len(forms) != n:
        raise FitError(f"{len(forms)} forms given for {n} responses; give one form, or one "
                       "per response", key="form")
    return forms


def _labels(responses: Sequence[FrequencyResponse], labels: Sequence[str] | None) -> list[str]:
    if labels is not None:
        labs = [str(x) for x in labels]
        if len(labs) != len(responses) or len(set(labs)) != len(labs):
            raise FitError("labels must be distinct, one per response", key="labels")
        return labs
    names = [r.name for r in responses]
    if all(names) and len(set(names)) == len(names) and not any("." in n for n in names):
        return names
    return [str(i) for i in range(len(responses))]


def _build(responses: Sequence[FrequencyResponse], forms: list[Form], labels: list[str],
           fit_range: tuple[float, float], conv: CostConvention, threshold: float,
           fixed: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
           initial: Mapping[str, float]) -> _Problem:
    multi = len(forms) > 1
    if multi:
        sig = forms[0].denominator_signature()
        for f in forms[1:]:
            if f.denominator_signature() != sig:
                raise FitError(
                    f"forms fitted simultaneously must share one denominator: {forms[0].name!r} "
                    f"has {forms[0].denominator_params}, {f.name!r} has {f.denominator_params}",
                    key="form")
    params: dict[str, Parameter] = {}
    maps: list[dict[str, str]] = []
    for form, lab in zip(forms, labels, strict=True):
        mp: dict[str, str] = {}
        shared = set(form.denominator_params)
        for p in form.param_names:
            full = p if (not multi or p in shared) else f"{lab}.{p}"
            mp[p] = full
            if full not in params:
                kind = form.kind(p)
                lo, hi = form.default_bounds.get(p, DEFAULT_BOUNDS[kind])
                params[full] = Parameter(full, kind, min=lo, max=hi)
        maps.append(mp)

    def resolve(key: str, what: str) -> list[str]:
        if key in params:
            return [key]
        hits = [n for n in params if n.rsplit(".", 1)[-1] == key]
        if hits:
            return hits
        raise FitError(f"unknown parameter {key!r} in {what}{suggest(key, list(params))}; "
                       f"valid parameters: {', '.join(params)}", key=f"{what}.{key}")

    for key, b in bounds.items():
        try:
            lo, hi = float(b[0]), float(b[1])
        except (TypeError, ValueError, IndexError) as e:
            raise FitError(f"bounds for {key!r} must be [min, max], got {b!r}",
                           key=f"bounds.{key}") from e
        if not lo < hi:
            raise FitError(f"bounds for {key!r}: min {lo:g} must be below max {hi:g}",
                           key=f"bounds.{key}")
        for n in resolve(key, "bounds"):
            params[n].min, params[n].max = lo, hi
    for key, v in fixed.items():
        val = _number(v, f"fixed.{key}")
        for n in resolve(key, "fixed"):
            if params[n].kind == "gain" and val == 0:
                raise FitError(f"fixed gain {key!r} must be nonzero", key=f"fixed.{key}")
            params[n].value, params[n].vary = val, False
    for key, v in initial.items():
        val = _number(v, f"initial.{key}")
        for n in resolve(key, "initial"):
            par = params[n]
            if not par.min <= val <= par.max:
                raise FitError(f"initial value {val:g} of {n!r} is outside its bounds "
                               f"[{par.min:g}, {par.max:g}]", key=f"initial.{key}")
            par.initial = val
    measured = [prepare(r, lab, fit_range, conv, threshold)
                for r, lab in zip(responses, labels, strict=True)]
    prob = _Problem(forms, labels, measured, conv, params, maps, check_range(fit_range))
    prob.free = [n for n, p in params.items() if p.vary]
    return prob


def _number(v: object, key: str) -> float:
    try:
        val = float(v)  # type: ignore[arg-type]
    except (TypeError, ValueError) as e:
        raise FitError(f"{key} must be a number, got {v!r} (references to other results are "
                       "resolved by the pipeline before the fit)", key=key) from e
    if not np.isfinite(val):
        raise FitError(f"{key} must be finite, got {val!r}", key=key)
    return val


# --- starts: closed-form gain and delay ------------------------------------------------
def _solve_gain_delay(prob: _Problem, values: dict[str, np.ndarray]) -> None:
    """For each response with a free gain/delay, set them (in place, per candidate row)
    to their best values given the other parameters."""
    for i, (form, m) in enumerate(zip(prob.forms, prob.measured, strict=True)):
        kname, tname = prob.maps[i][form.gain], prob.maps[i].get(form.delay or "", None)
        kp = prob.params[kname]
        tp = prob.params[tname] if tname else None
        loc = prob.values_for(i, values)
        loc[form.gain] = 1.0
        if form.delay is not None:
            loc[form.delay] = 0.0 if (tp is not None and tp.vary) else loc[form.delay]
        g0, ph0 = form.gain_phase(m.omega, loc)
        w = m.weight
        if kp.vary:
            lnk = np.sum(w * (m.gain_db - g0), axis=-1, keepdims=True) / np.sum(w) / LN10_DB
            lo, hi = kp.x_bounds() if kp.mode in ("log", "logabs") else (-np.inf, np.inf)
            mag = np.exp(np.clip(lnk, lo, hi))
            signs = {"log": [1.0], "neglog": [-1.0]}.get(kp.mode, [1.0, -1.0])
        else:
            mag = np.full((g0.shape[0], 1), abs(kp.value))
            signs = [float(np.sign(kp.value))]
        best_c = np.full((g0.shape[0], 1), np.inf)
        best_k = np.ones_like(best_c)
        best_t = np.zeros_like(best_c)
        wd = m.omega * DEG
        for sgn in signs:
            rho = m.phase_deg - ph0 - (0.0 if sgn > 0 else 180.0)
            if tp is not None and tp.vary:
                ks = np.arange(-3, 4) * 360.0
                for k in ks:
                    tau = -np.sum(w * wd * (rho + k), axis=-1, keepdims=True) / np.sum(w * wd**2)
                    tau = np.clip(tau, tp.min, tp.max)
                    d = rho + k + wd * tau
                    c = np.sum(w * d**2, axis=-1, keepdims=True)
                    better = c < best_c
                    best_c = np.where(better, c, best_c)
                    best_t = np.where(better, tau, best_t)
                    best_k = np.where(better, sgn, best_k)
            else:
                d = rho + branch_offset(rho, np.zeros_like(rho))
                c = np.sum(w * d**2, axis=-1, keepdims=True)
                better = c < best_c
                best_c = np.where(better, c, best_c)
                best_k = np.where(better, sgn, best_k)
        if kp.vary:
            values[kname] = best_k * mag if kp.mode == "logabs" else np.clip(
                best_k * mag, kp.min, kp.max)
        if tp is not None and tp.vary:
            values[tname] = best_t  # type: ignore[index]


def _data_start(prob: _Problem) -> dict[str, float]:
    """Omega of the last free denominator quadratic at the measured steepest phase
    descent, zeta from the slope there (2nd order: dphi/d ln omega = -1/zeta rad)."""
    m = prob.measured[0]
    lo, hi = prob.fit_range
    out: dict[str, float] = {}
    if len(m.omega) >= 3:
        slope = np.gradient(np.radians(m.phase_deg), np.log(m.omega))
        j = int(np.argmin(slope[1:-1])) + 1
        w0, z0 = float(m.omega[j]), float(np.clip(-1.0 / min(slope[j], -1e-3), 0.05, 2.0))
    else:
        w0, z0 = float(np.sqrt(lo * hi)), 0.5
    form = prob.forms[0]
    quads = [f for f in form.denominator if isinstance(f, Quadratic)]
    for q_i, q in enumerate(reversed(quads)):
        out[q.omega] = w0 if q_i == 0 else lo
        out[q.zeta] = z0 if q_i == 0 else 0.1
    for i, f in enumerate(prob.forms):
        reals = [g for g in (*f.numerator, *f.denominator) if isinstance(g, RealRoot)]
        for j, r in enumerate(reals):
            out[prob.maps[i][r.a]] = float(np.sqrt(lo * w0) * (2.0 ** (j - len(reals) / 2)))
    res = {}
    for n, v in out.items():
        p = prob.params.get(n)
        if p is not None and p.vary and p.kind not in ("gain", "delay"):
            res[n] = float(np.clip(v, p.min, p.max))
    return res


# --- polishing and bookkeeping --------------------------------------------------------
@dataclass
class _Solution:
    cost: float
    values: dict[str, float]
    status: int
    message: str


def _canonical(prob: _Problem, values: dict[str, float]) -> dict[str, float]:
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


def _distance(prob: _Problem, a: Mapping[str, float], b: Mapping[str, float]) -> float:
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


def _polish(prob: _Problem, start: Mapping[str, float], max_nfev: int) -> _Solution:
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
        return _Solution(np.inf, vals(x0), -1, f"least_squares failed: {e}")
    v = _canonical(prob, vals(res.x))
    r = prob.residual(v)
    cost = float(r @ r) if np.all(np.isfinite(r)) else np.inf
    return _Solution(cost, v, int(res.status), str(res.message))


def _candidates(prob: _Problem, n_samples: int, seed: int) -> tuple[list[dict[str, float]],
                                                                    np.ndarray]:
    """Sobol candidates (+ data and user starts first) with closed-form gain and delay,
    and their costs."""
    sampled = [prob.params[n] for n in prob.free
               if prob.params[n].kind not in ("gain", "delay")]
    rows: list[dict[str, float]] = []
    data = _data_start(prob)
    user = {n: p.initial for n, p in prob.params.items() if p.initial is not None and p.vary}
    centre = {p.name: float(p.from_x(float(np.mean(p.sample_box(prob.fit_range)))))
              for p in sampled}
    rows.append({**centre, **data, **{n: v for n, v in user.items() if n in centre}})
    if sampled:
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
    _solve_gain_delay(prob, values)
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
) -> FitResult:
    """Fit ``form`` (one, or one per response sharing a denominator) to ``responses``
    over ``fit_range`` (rad/s).  See the module docstring for the method."""
    if isinstance(responses, FrequencyResponse):
        responses = [responses]
    responses = list(responses)
    if not responses:
        raise FitError("no response to fit", key="responses")
    conv = convention if convention is not None else CostConvention()
    forms = _as_forms(form, len(responses))
    labs = _labels(responses, labels)
    prob = _build(responses, forms, labs, fit_range, conv, coherence_threshold,
                  fixed or {}, bounds or {}, initial or {})
    nfree = len(prob.free)
    n_samp = n_samples if n_samples is not None else int(
        2 ** np.ceil(np.log2(min(2048, max(128, 48 * nfree)))))
    n_pol = n_polish if n_polish is not None else int(min(40, max(8, 3 * nfree)))
    warnings: list[str] = []
    if nfree == 0:
        sols = [_Solution(float(np.sum(prob.residual(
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
        sols = [_polish(prob, cands[k], 25 * (nfree + 1)) for k in picks]
        sols.sort(key=lambda s: s.cost)
        for j in range(min(N_FINAL, len(sols))):
            if sols[j].status == 0 and np.isfinite(sols[j].cost):
                sols[j] = _polish(prob, sols[j].values, 80 * (nfree + 1))
    return _result(prob, sols, name, forms, coherence_threshold, warnings)


def _result(prob: _Problem, sols: list[_Solution], name: str, forms: list[Form],
            threshold: float, warnings: list[str]) -> FitResult:
    ok = [s for s in sols if np.isfinite(s.cost)]
    form_name = "+".join(f.name for f in forms)
    if not ok:
        msg = "; ".join(sorted({s.message for s in sols})) or "optimizer failed"
        best = sols[0]
        return _assemble(prob, best, name, form_name, threshold, converged=False,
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
    return _assemble(prob, best, name, form_name, threshold, converged=converged, message=msg,
                     n_starts=len(sols), n_best=n_best, ill=ill, warnings=warnings)


def _distance_one(prob: _Problem, n: str, a: float, b: float) -> float:
    return _distance(_OneProb(prob, n), {n: a}, {n: b})  # type: ignore[arg-type]


class _OneProb:
    def __init__(self, prob: _Problem, n: str) -> None:
        self.free = [n]
        self.params = prob.params
        self.fit_range = prob.fit_range


def _covariance(prob: _Problem, values: dict[str, float], cost: float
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
    sig_g = np.concatenate([mm.sigma_gain_db for mm in prob.measured])
    with_noise = bool(np.all(np.isfinite(sig_g)) and np.all(sig_g > 0))
    with np.errstate(invalid="ignore"):
        if with_noise:
            wts = np.concatenate([np.concatenate([np.sqrt(mm.weight),
                                                  np.sqrt(prob.conv.K * mm.weight)])
                                  for mm in prob.measured])
            sig = np.concatenate([np.concatenate([mm.sigma_gain_db, mm.sigma_phase_deg])
                                  for mm in prob.measured])
            C = A @ (U.T * (wts * sig))  # (J^T J)^-1 J^T diag(std of each residual)
            M = C @ C.T
            basis = "random error"
        else:
            dof = m - n
            s2 = cost / dof if dof > 0 else np.nan
            M = s2 * (A @ A.T)
            basis = "residual variance"
    return M, basis, notes


def _assemble(prob: _Problem, sol: _Solution, name: str, form_name: str, threshold: float,
              *, converged: bool, message: str, n_starts: int, n_best: int, ill: bool,
              warnings: list[str]) -> FitResult:
    values = sol.values
    notes = list(warnings)
    free = prob.free
    if free and converged and np.isfinite(sol.cost):
        cov, basis, cnotes = _covariance(prob, values, sol.cost)
        notes += cnotes
        with np.errstate(invalid="ignore", divide="ignore"):
            se = np.sqrt(np.diag(cov))
            corr = cov / np.outer(se, se)
        message += f"; standard errors from the {basis}"
    else:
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
    notes += _physics(prob, values)
    for mm in prob.measured:
        if mm.n_dropped:
            notes.append(f"response {mm.label!r}: {mm.n_dropped} of {prob.conv.n_points} cost "
                         "points lie outside the coherent data and were dropped")
    if not converged:
        notes.append(f"fit did not converge: {message}")
    per: list[ResponseFit] = []
    for i, (form, mm) in enumerate(zip(prob.forms, prob.measured, strict=True)):
        loc = prob.values_for(i, values)
        g, ph = form.gain_phase(mm.omega, loc)
        off = branch_offset(mm.phase_deg, ph)
        r = _residuals(mm, prob.conv, g, ph)
        per.append(ResponseFit(mm.label, mm.omega, mm.gain_db, mm.phase_deg, g, ph - off,
                               float(r @ r)))
    ratings = [prob.conv.rating(rf.cost) for rf in per]
    rating = max(ratings, key=["good", "acceptable", "poor"].index)
    if not converged:
        rating = "poor"
    forms = list(prob.forms)
    vals_per = [dict(prob.values_for(i, values)) for i in range(len(forms))]

    def evaluate(omega: np.ndarray, i: int = 0) -> np.ndarray:
        return forms[i].response(np.asarray(omega, float), vals_per[i])

    return FitResult(
        name=name, form=form_name, responses=tuple(prob.labels), range=prob.fit_range,
        params=params, cost=float(sum(rf.cost for rf in per)), rating=rating,
        per_response=tuple(per), convention=prob.conv, evaluate=evaluate, converged=converged,
        message=message, n_starts=n_starts, n_best_basin=n_best, ill_posed=ill,
        correlation=np.asarray(corr), correlation_names=tuple(free),
        warnings=tuple(dict.fromkeys(notes)), coherence_threshold=threshold,
    )


def _physics(prob: _Problem, values: Mapping[str, float]) -> list[str]:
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
