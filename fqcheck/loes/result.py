"""FitResult: the frozen result of the LOES stage."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np


@dataclass(frozen=True)
class CostConvention:
    """How the match cost is computed (seed Eqs. 2-3 by default).

    C = norm * sum_i W_i [ (G_HOS - G_LOES)_i^2 + K (phi_HOS - phi_LOES)_i^2 ]

    with gain in dB, phase in deg, at ``n_points`` frequencies log-spaced over the
    fit range; ``norm`` is 1 (seed) or 20/n (MIL-STD-1797A practice); W_i is 1
    (seed) or CIFER's coherence weight [1.58 (1 - exp(-gamma^2))]^2.
    """

    name: str = "seed"
    K: float = 0.02
    n_points: int = 20
    normalise_20_over_n: bool = False
    coherence_weighting: bool = False
    good_max: float = 25.0
    acceptable_max: float = 50.0
    tag: str = ""  # confidence tag of the convention's numbers, e.g. "[seed]", "[unverified]"
    # what the parameters minimise: "cost" (this convention's C) or "weighted" (the
    # statistically weighted misfit on the response's own grid, docs/loes.md; the cost
    # and rating are still this convention's C at the result)
    objective: str = "cost"

    def rating(self, cost: float) -> str:
        """'good', 'acceptable' or 'poor' against this convention's thresholds."""
        if not np.isfinite(cost):
            return "poor"
        if cost <= self.good_max:
            return "good"
        if cost <= self.acceptable_max:
            return "acceptable"
        return "poor"

    def describe(self) -> str:
        norm = "20/n" if self.normalise_20_over_n else "1"
        w = "coherence-weighted (CIFER)" if self.coherence_weighting else "unweighted"
        est = ("; parameters from the statistically weighted misfit (inverse random error, "
               "every coherent grid point, correlations)" if self.objective == "weighted"
               else "")
        return (
            f"{self.name}: C = {norm} x sum[(dG dB)^2 + {self.K:g} (dphi deg)^2], "
            f"{self.n_points} log-spaced points, {w}; good <= {self.good_max:g}, "
            f"acceptable <= {self.acceptable_max:g}" + (f" {self.tag}" if self.tag else "")
            + est
        )


@dataclass(frozen=True)
class ParamResult:
    """One LOES parameter after the fit (lmfit-style: value, vary, bounds, stderr)."""

    name: str
    value: float
    fixed: bool
    stderr: float = float("nan")  # NaN for fixed parameters or when not estimable
    min: float = -np.inf
    max: float = np.inf
    at_bound: bool = False
    units: str = ""
    source: str = ""  # for a value fixed from another result: the reference, e.g. phugoid.a.omega


@dataclass(frozen=True)
class ResponseFit:
    """The match of one response in a (possibly simultaneous) fit, at the cost points."""

    response: str
    omega: np.ndarray  # the n_points cost frequencies, rad/s
    measured_gain_db: np.ndarray
    measured_phase_deg: np.ndarray
    loes_gain_db: np.ndarray
    loes_phase_deg: np.ndarray  # on the same 360 deg branch as the measured phase
    cost: float

    @property
    def mismatch_gain_db(self) -> np.ndarray:
        """HOS/LOES gain mismatch, dB."""
        return np.asarray(self.measured_gain_db - self.loes_gain_db)

    @property
    def mismatch_phase_deg(self) -> np.ndarray:
        """HOS/LOES phase mismatch, deg."""
        return np.asarray(self.measured_phase_deg - self.loes_phase_deg)


@dataclass(frozen=True)
class FitResult:
    """A LOES fit of one or several responses sharing one denominator.

    ``evaluate(omega, i)`` returns the fitted LOES H(j omega) of the i-th response.
    ``converged`` False means the optimizer failed; ``message`` says why; the
    result is then reported, never raised.
    """

    name: str
    form: str
    responses: tuple[str, ...]
    range: tuple[float, float]
    params: Mapping[str, ParamResult]
    cost: float
    rating: str
    per_response: tuple[ResponseFit, ...]
    convention: CostConvention
    evaluate: Callable[[np.ndarray, int], np.ndarray] = field(repr=False, compare=False)
    converged: bool = True
    message: str = ""
    n_starts: int = 0
    n_best_basin: int = 0
    ill_posed: bool = False
    correlation: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    correlation_names: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()
    coherence_threshold: float = 0.6  # points below it were not used in the fit
    # what ParamResult.stderr (1 sigma) is made of: "random error" (the response's random
    # error propagated through the fit, correlations along omega included), "residual
    # variance" (the fit's residual scatter: no random error known), "" (none computed)
    stderr_basis: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "params", MappingProxyType(dict(self.params)))

    def __reduce__(self) -> tuple[object, ...]:
        # a read-only mapping does not pickle; the result crosses processes and the cache
        state = {f: getattr(self, f) for f in self.__dataclass_fields__}
        state["params"] = dict(self.params)
        return (_rebuild_fit_result, (state,))

    def value(self, name: str) -> float:
        return self.params[name].value

    def _repr_html_(self) -> str:
        from fqcheck.loes.display import fit_html

        return fit_html(self)


def _rebuild_fit_result(state: dict[str, object]) -> FitResult:
    return FitResult(**state)  # type: ignore[arg-type]
