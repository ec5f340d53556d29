"""python-control interop: frequency responses, fitted LOES and models as ``control`` objects.

    to_frd(fr) -> control.FrequencyResponseData          (H on fr.omega, SISO)
    from_frd(frd, ...) -> FrequencyResponse               (and back)
    transfer_function(fit, response=0) -> LoesSystem(system, delay_s)
    transfer_function(fit, response=0, pade=5) -> LoesSystem(system incl. Pade, 0.0)
    model_spec(sys, delay=0.0) -> {num, den, delay} | {A, B, C, D, delay, input, output}

A LOES form H(s) = K prod(numerator factors) / prod(denominator factors) e^(-tau s)
(``fqcheck.loes.forms``) becomes the rational part K N(s)/D(s) with N, D the products of
s, (s + a) and (s^2 + 2 zeta omega s + omega^2), and the pure delay tau, which
python-control's LTI systems cannot hold: H(j omega) = system(j omega) e^(-j omega delay_s)
in both forms of the result (with ``pade=n`` the delay is inside ``system`` as the
(n, n) Pade approximant ``control.pade`` and ``delay_s`` is 0).

A ``FrequencyResponseData`` holds no coherence or random error: ``from_frd`` takes them as
arguments.  Without them the response is a model's (coherence 1, random error 0); a
measured response needs both, since its errors decide every pass (docs/statistics.md).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np

from fqcheck.errors import DataError
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.factors import Integrator, Quadratic, RealRoot
from fqcheck.loes.result import FitResult


def _control() -> Any:
    import control

    return control


class LoesSystem(NamedTuple):
    """A fitted LOES as python-control sees it: H(s) = system(s) e^(-delay_s s)."""

    system: Any  # control.TransferFunction
    delay_s: float


def to_frd(fr: FrequencyResponse) -> Any:
    """``fr`` as a SISO ``control.FrequencyResponseData`` (omega in rad/s, complex H),
    named after the response, its input and output."""
    ct = _control()
    return ct.FrequencyResponseData(np.asarray(fr.H, dtype=complex), np.asarray(fr.omega),
                                    name=fr.name or None, inputs=fr.input or "u",
                                    outputs=fr.output or "y")


def _frd_data(frd: Any) -> tuple[np.ndarray, np.ndarray]:
    data = getattr(frd, "frdata", None)
    if data is None:
        data = frd.fresp
    arr = np.asarray(data)
    if arr.ndim == 3 and arr.shape[:2] != (1, 1):
        raise DataError(f"a FrequencyResponseData with {arr.shape[0]} outputs and "
                        f"{arr.shape[1]} inputs is not SISO; select one channel first",
                        key="frd")
    return np.asarray(frd.omega, dtype=float), arr.reshape(-1)


def from_frd(frd: Any, *, name: str | None = None, input: str | None = None,
             output: str | None = None, input_units: str = "", output_units: str = "",
             coherence: np.ndarray | None = None,
             random_error: np.ndarray | None = None) -> FrequencyResponse:
    """A SISO ``control.FrequencyResponseData`` as a FrequencyResponse.

    With ``coherence`` and ``random_error`` (both, one value per frequency) it is a
    measured response; with neither, a model's (coherence 1, random error 0).  Names
    default to the FRD's own."""
    omega, H = _frd_data(frd)
    n = omega.size
    if (coherence is None) != (random_error is None):
        raise DataError("a measured response needs both coherence and random_error; "
                        "give both, or neither for a model", key="coherence")
    measured = coherence is not None
    labels_in = list(getattr(frd, "input_labels", []) or [])
    labels_out = list(getattr(frd, "output_labels", []) or [])
    return FrequencyResponse(
        name=name if name is not None else str(getattr(frd, "name", "") or ""),
        input=input if input is not None else (labels_in[0] if labels_in else "u"),
        output=output if output is not None else (labels_out[0] if labels_out else "y"),
        omega=omega, H=H,
        coherence=np.asarray(coherence, float) if measured else np.ones(n),
        random_error=np.asarray(random_error, float) if measured else np.zeros(n),
        input_units=input_units, output_units=output_units,
        source="measured" if measured else "model", method={"from": "control.frd"})


def _poly(factors: tuple[Any, ...], values: Mapping[str, float]) -> np.ndarray:
    out = np.array([1.0])
    for f in factors:
        if isinstance(f, Integrator):
            p = np.array([1.0, 0.0])
        elif isinstance(f, RealRoot):
            p = np.array([1.0, values[f.a]])
        elif isinstance(f, Quadratic):
            z, w = values[f.zeta], values[f.omega]
            p = np.array([1.0, 2.0 * z * w, w * w])
        else:  # a factor type this module does not know: refuse rather than guess
            raise TypeError(f"unknown factor {type(f).__name__}")
        out = np.polymul(out, p)
    return out


def transfer_function(fit: FitResult, response: int | str = 0, *,
                      pade: int | None = None) -> LoesSystem:
    """The fitted LOES of one response of ``fit`` (index or label) as a
    ``control.TransferFunction`` K N(s)/D(s) and its delay (see the module docstring;
    ``pade=n`` folds the delay into the system as an (n, n) Pade approximant)."""
    forms = getattr(fit.evaluate, "forms", None)  # a LoesEvaluator: the forms and values
    values_all = getattr(fit.evaluate, "values", None)
    if forms is None or values_all is None:
        raise DataError(f"fit {fit.name!r} carries no fitted form to convert", key="fit")
    i = fit.responses.index(response) if isinstance(response, str) else int(response)
    form, values = forms[i], values_all[i]
    num = values[form.gain] * _poly(form.numerator, values)
    den = _poly(form.denominator, values)
    delay = float(values[form.delay]) if form.delay is not None else 0.0
    ct = _control()
    label = fit.responses[i] if i < len(fit.responses) else ""
    system = ct.tf(num, den, name=f"{fit.name}:{label}" if label else (fit.name or None))
    if pade is None or delay == 0.0:
        return LoesSystem(system, delay)
    if pade < 1:
        raise DataError(f"pade must be an order >= 1, got {pade}", key="pade")
    pn, pd = ct.pade(delay, int(pade))
    return LoesSystem(system * ct.tf(pn, pd), 0.0)


def model_spec(system: Any, delay: float = 0.0, input: int = 0, output: int = 0
               ) -> dict[str, Any]:
    """A spec ``model`` mapping from a python-control system: {num, den, delay} for a SISO
    TransferFunction, {A, B, C, D, delay, input, output} for a StateSpace."""
    ct = _control()
    if isinstance(system, ct.StateSpace):
        return {"A": np.asarray(system.A, float).tolist(),
                "B": np.asarray(system.B, float).tolist(),
                "C": np.asarray(system.C, float).tolist(),
                "D": np.asarray(system.D, float).tolist(),
                "delay": float(delay), "input": int(input), "output": int(output)}
    if isinstance(system, ct.TransferFunction):
        num = np.asarray(system.num[output][input], float)
        den = np.asarray(system.den[output][input], float)
        if system.isdtime(strict=True):
            raise DataError("a discrete-time system is not a model of fqcheck (continuous "
                            "time, s)", key="model")
        return {"num": num.tolist(), "den": den.tolist(), "delay": float(delay)}
    raise DataError(f"a model must be a control.TransferFunction or StateSpace, not "
                    f"{type(system).__name__}", key="model")


def is_control_system(value: object) -> bool:
    """True for a python-control LTI system (without importing control when it is not
    loaded: nothing else can be one)."""
    import sys

    ct = sys.modules.get("control")
    return ct is not None and isinstance(value, ct.LTI)


__all__ = ["LoesSystem", "from_frd", "is_control_system", "model_spec", "to_frd",
           "transfer_function"]
