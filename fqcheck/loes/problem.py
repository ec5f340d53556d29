"""The fitting problem: parameters, measured points and residuals of one LOES fit.

``build`` turns responses, forms and the user's fixed/bounds/initial values into a
``Problem``: per-response measured cost points (``cost.prepare``), every parameter
(``params.Parameter``), and the map from each form's parameter names to full names
(shared denominator; ``<label>.<name>`` per response). Residuals, weighted as the cost
convention says, r = [sqrt(w) dG, sqrt(w K) dphi] (dG in dB, dphi in deg), and their
Jacobian in natural units; the closed-form best gain and delay; a start from the data.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from fqcheck.errors import FitError
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes import smoothing
from fqcheck.loes.cost import (
    Measured,
    branch_offset,
    check_range,
    prepare,
    prepare_weighted,
    residuals,
)
from fqcheck.loes.factors import Quadratic, RealRoot
from fqcheck.loes.forms import DEG, LN10_DB, Form, get_form, suggest
from fqcheck.loes.params import DEFAULT_BOUNDS, Parameter
from fqcheck.loes.result import CostConvention


@dataclass
class Problem:
    forms: list[Form]
    labels: list[str]
    measured: list[Measured]  # the points of the objective
    conv: CostConvention
    params: dict[str, Parameter]
    maps: list[dict[str, str]]  # per response: form parameter name -> full name
    fit_range: tuple[float, float]
    free: list[str] = field(default_factory=list)
    rating_points: list[Measured] = field(default_factory=list)  # the convention's cost points

    def values_for(self, i: int, values: Mapping[str, object]) -> dict[str, object]:
        return {p: values[full] for p, full in self.maps[i].items()}

    def model_gain_phase(self, i: int, m: Measured, values: Mapping[str, object]
                         ) -> tuple[np.ndarray, np.ndarray]:
        """The i-th LOES at ``m``'s points as the estimate sees it (``smoothing``)."""
        return smoothing.gain_phase(self.forms[i], m.omega, self.values_for(i, values),
                                    m.smoothing())

    def residual_parts(self, values: Mapping[str, object],
                       points: list[Measured] | None = None) -> list[np.ndarray]:
        out = []
        for i, m in enumerate(self.measured if points is None else points):
            g, ph = self.model_gain_phase(i, m, values)
            out.append(residuals(m, self.conv, g, ph))
        return out

    def residual(self, values: Mapping[str, object]) -> np.ndarray:
        return np.concatenate(self.residual_parts(values), axis=-1)

    def jacobian(self, values: Mapping[str, float],
                 points: list[Measured] | None = None) -> np.ndarray:
        """d r / d p for the free parameters, natural units (m x n_free)."""
        blocks = []
        col = {n: j for j, n in enumerate(self.free)}
        for i, m in enumerate(self.measured if points is None else points):
            d = smoothing.dlog(self.forms[i], m.omega, self.values_for(i, values),
                               m.smoothing())
            sw = np.sqrt(m.weight)
            k = self.conv.K if m.phase_weight is None else m.phase_weight
            n = len(m.omega)
            blk = np.zeros((2 * n, len(self.free)))
            for p, full in self.maps[i].items():
                if full in col:
                    blk[:n, col[full]] = -sw * LN10_DB * d[p].real
                    blk[n:, col[full]] = -np.sqrt(k) * sw * DEG * d[p].imag
            blocks.append(blk)
        return np.vstack(blocks)


# --- set-up ---------------------------------------------------------------------------
def as_forms(form: str | Form | Sequence[str | Form], n: int) -> list[Form]:
    if isinstance(form, str | Form):
        return [get_form(form)] * n
    forms = [get_form(f) for f in form]
    if len(forms) != n:
        raise FitError(f"{len(forms)} forms given for {n} responses; give one form, or one "
                       "per response", key="form")
    return forms


def labels_of(responses: Sequence[FrequencyResponse], labels: Sequence[str] | None) -> list[str]:
    if labels is not None:
        labs = [str(x) for x in labels]
        if len(labs) != len(responses) or len(set(labs)) != len(labs):
            raise FitError("labels must be distinct, one per response", key="labels")
        return labs
    names = [r.name for r in responses]
    if all(names) and len(set(names)) == len(names) and not any("." in n for n in names):
        return names
    return [str(i) for i in range(len(responses))]


def build(responses: Sequence[FrequencyResponse], forms: list[Form], labels: list[str],
           fit_range: tuple[float, float], conv: CostConvention, threshold: float,
           fixed: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
           initial: Mapping[str, float], share: Sequence[str] = ()) -> Problem:
    multi = len(forms) > 1
    for name in share:
        missing = [f.name for f in forms if name not in f.param_names]
        if missing or not multi:
            raise FitError(f"cannot share {name!r}: " + (
                f"form(s) {', '.join(missing)} have no such parameter" if missing else
                "only a simultaneous fit of several responses shares parameters"),
                key=f"share.{name}")
        kinds = {f.kind(name) for f in forms}
        if len(kinds) > 1:
            raise FitError(f"cannot share {name!r}: it is a {' and a '.join(sorted(kinds))} "
                           "in the forms", key=f"share.{name}")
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
    for form, lab, r in zip(forms, labels, responses, strict=True):
        mp: dict[str, str] = {}
        shared = set(form.denominator_params) | set(share)
        for p in form.param_names:
            full = p if (not multi or p in shared) else f"{lab}.{p}"
            mp[p] = full
            if full not in params:
                kind = form.kind(p)
                lo, hi = form.default_bounds.get(p, DEFAULT_BOUNDS[kind])
                params[full] = Parameter(full, kind, min=lo, max=hi,
                                         gain_units=gain_units(form, r) if kind == "gain"
                                         else "")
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
            par = params[n]
            if par.kind == "gain" and val == 0:
                raise FitError(f"fixed gain {key!r} must be nonzero", key=f"fixed.{key}")
            if par.kind == "delay" and not val >= par.min:  # e^(+0.5 s) is no delay
                raise FitError(f"fixed delay {val:g} s of {n!r} is below its lower bound "
                               f"{par.min:g} s", key=f"fixed.{key}",
                               hint=f"a delay is not negative; widen its bounds ('bounds: "
                               f"{{{key}: [lo, hi]}}') if the value is meant")
            par.value, par.vary = val, False
    for key, v in initial.items():
        val = _number(v, f"initial.{key}")
        for n in resolve(key, "initial"):
            par = params[n]
            if not par.min <= val <= par.max:
                raise FitError(f"initial value {val:g} of {n!r} is outside its bounds "
                               f"[{par.min:g}, {par.max:g}]", key=f"initial.{key}")
            par.initial = val
    rating = [prepare(r, lab, fit_range, conv, threshold)
              for r, lab in zip(responses, labels, strict=True)]
    measured = rating if conv.objective == "cost" else [
        prepare_weighted(r, lab, fit_range, threshold)
        for r, lab in zip(responses, labels, strict=True)]
    prob = Problem(forms, labels, measured, conv, params, maps, check_range(fit_range),
                   rating_points=rating)
    prob.free = [n for n, p in params.items() if p.vary]
    return prob


def gain_units(form: Form, response: FrequencyResponse) -> str:
    """Units of the form's gain K: H ~ K s^(n - d) at high frequency (n, d the orders of
    the numerator and denominator), so K is in the response's gain units times
    time^(d - n), e.g. '(deg/s)/lbf/s' for pitch_rate_sp; '' when the response's units
    are not stated."""
    from fqcheck.data.units import ratio

    g = ratio(response.output_units, response.input_units)
    if not g:
        return ""
    def order(f: object) -> int:
        return 2 if isinstance(f, Quadratic) else 1

    p = sum(order(f) for f in form.numerator) - sum(order(f) for f in form.denominator)
    if p == 0:
        return g
    op, q = ("/", -p) if p < 0 else ("*", p)
    return f"{g}{op}s" + (f"^{q}" if q != 1 else "")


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
def solve_gain_delay(prob: Problem, values: dict[str, np.ndarray]) -> None:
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


def data_start(prob: Problem) -> dict[str, float]:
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
class Solution:
    cost: float
    values: dict[str, float]
    status: int
    message: str

