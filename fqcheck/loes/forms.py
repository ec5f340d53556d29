"""Low-order forms: H(s) = K * prod(numerator factors) / prod(denominator factors) * e^(-tau s).

K is the gain *as written* in the seed's equations: the coefficient of the
highest power of s in the numerator (the high-frequency gain of the factored
form), not the DC gain.  The DC gain follows from it, e.g. for
``first_over_first`` it is K zero / pole.  A negative K adds 180 deg of phase.

The phase of H is the sum of the factor phases (see ``factors``) minus
omega tau, continuous in omega, so a LOES never needs unwrapping.

Factors of one type within one polynomial are *exchangeable* (swapping
1/T_theta1 and 1/T_theta2, or the phugoid and short-period quadratics, gives
the same H).  The fit labels them in the order written, ascending: real roots by
their value, quadratics by their frequency (so omega_ph < omega_sp,
inv_T_theta1 <= inv_T_theta2, inv_T_S <= inv_T_R).  ``docs/loes.md`` lists
every registered form with its formula and parameter names.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fqcheck.errors import FitError
from fqcheck.loes.factors import Factor, Integrator, Quadratic, RealRoot, Values

LN10_DB = 20.0 / np.log(10.0)  # dB per neper
DEG = 180.0 / np.pi


@dataclass(frozen=True)
class Form:
    """A factored low-order form.  ``gain``/``delay`` name the K and tau parameters
    (``delay`` None for a form without delay).  ``default_bounds`` overrides the
    kind-based defaults of ``params.default_bounds`` for named parameters."""

    name: str
    numerator: tuple[Factor, ...]
    denominator: tuple[Factor, ...]
    gain: str = "K"
    delay: str | None = "tau"
    description: str = ""
    rhp_zeros_expected: bool = False
    default_bounds: Mapping[str, tuple[float, float]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        names = self.param_names
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise FitError(f"form {self.name!r}: parameter names used twice: {dup}")
        if any("." in n for n in names):
            raise FitError(f"form {self.name!r}: parameter names must not contain '.'")

    # --- parameter bookkeeping -------------------------------------------------
    @property
    def numerator_params(self) -> tuple[str, ...]:
        return tuple(p for f in self.numerator for p in f.params)

    @property
    def denominator_params(self) -> tuple[str, ...]:
        return tuple(p for f in self.denominator for p in f.params)

    @property
    def param_names(self) -> tuple[str, ...]:
        names = [self.gain, *self.numerator_params, *self.denominator_params]
        if self.delay is not None:
            names.append(self.delay)
        return tuple(names)

    def kind(self, name: str) -> str:
        """'gain', 'delay', 'zeta', 'frequency' or 'inv_time' (a real root, rad/s)."""
        if name == self.gain:
            return "gain"
        if name == self.delay:
            return "delay"
        for f in (*self.numerator, *self.denominator):
            if isinstance(f, Quadratic):
                if name == f.zeta:
                    return "zeta"
                if name == f.omega:
                    return "frequency"
            elif isinstance(f, RealRoot) and name == f.a:
                return "inv_time"
        raise KeyError(name)

    def denominator_signature(self) -> tuple[tuple[str, ...], ...]:
        """Structure of the denominator (factor types and parameter names), for
        checking that forms fitted simultaneously share it."""
        return tuple((type(f).__name__, *f.params) for f in self.denominator)

    def exchangeable_groups(self) -> list[list[Factor]]:
        """Groups of same-type factors within one polynomial (see module doc)."""
        groups: list[list[Factor]] = []
        for poly in (self.numerator, self.denominator):
            for typ in (RealRoot, Quadratic):
                g: list[Factor] = [f for f in poly if isinstance(f, typ)]
                if len(g) > 1:
                    groups.append(g)
        return groups

    # --- evaluation --------------------------------------------------------------
    def log_response(self, omega: np.ndarray, values: Values) -> np.ndarray:
        """ln H(j omega) with a continuous phase (imaginary part, rad)."""
        k = values[self.gain]
        out = np.log(np.abs(k)) + 1j * np.pi * (np.asarray(k) < 0) + 0j * omega
        for f in self.numerator:
            out = out + f.log(omega, values)
        for f in self.denominator:
            out = out - f.log(omega, values)
        if self.delay is not None:
            out = out - 1j * omega * values[self.delay]
        return np.asarray(out)

    def dlog(self, omega: np.ndarray, values: Values) -> dict[str, np.ndarray]:
        """d ln H / dp for every parameter p (complex, same shape as omega)."""
        d: dict[str, np.ndarray] = {
            self.gain: np.ones_like(omega, dtype=complex) / values[self.gain]
        }
        for f in self.numerator:
            d.update(f.dlog(omega, values))
        for f in self.denominator:
            d.update({p: -v for p, v in f.dlog(omega, values).items()})
        if self.delay is not None:
            d[self.delay] = -1j * omega + 0j
        return d

    def gain_phase(self, omega: np.ndarray, values: Values) -> tuple[np.ndarray, np.ndarray]:
        """(gain dB, continuous phase deg) at ``omega`` rad/s."""
        lh = self.log_response(omega, values)
        return LN10_DB * lh.real, DEG * lh.imag

    def response(self, omega: np.ndarray, values: Values) -> np.ndarray:
        """Complex H(j omega)."""
        return np.asarray(np.exp(self.log_response(np.asarray(omega, float), values)))

    def formula(self) -> str:
        num = " ".join(f.describe() for f in self.numerator)
        den = " ".join(f.describe() for f in self.denominator) or "1"
        delay = f" e^(-{self.delay} s)" if self.delay else ""
        return f"{self.gain} {num}{delay} / ({den})".replace("  ", " ")


# --- registry ------------------------------------------------------------------------
def _sp() -> Quadratic:
    return Quadratic("zeta_sp", "omega_sp")


def _lat_den() -> tuple[Factor, ...]:
    return (RealRoot("inv_T_S"), RealRoot("inv_T_R"), Quadratic("zeta_d", "omega_d"))


_DEN4 = (Quadratic("zeta_ph", "omega_ph"), Quadratic("zeta_sp", "omega_sp"))

FORMS: dict[str, Form] = {
    f.name: f
    for f in (
        Form("second_order", (), (Quadratic("zeta", "omega"),),
             description="seed Eq. 6: inceptor / feel system"),
        Form("first_over_first", (RealRoot("zero"),), (RealRoot("pole"),),
             description="K (s + zero) e^(-tau s)/(s + pole); seed SIMONA motion fit: "
             "zero = pole = 100 fixed, tau free; DC gain = K zero/pole"),
        Form("pitch_rate_sp", (RealRoot("inv_T_theta2"),), (_sp(),),
             description="short-period pitch rate q/F"),
        Form("normal_accel_sp", (), (_sp(),),
             description="short-period normal acceleration nz/F"),
        Form("alpha_sp", (), (_sp(),),
             description="short-period angle of attack alpha/F"),
        Form("pitch_rate_4th", (Integrator(), RealRoot("inv_T_theta1"), RealRoot("inv_T_theta2")),
             _DEN4, description="seed Eq. 4: q/dcc with phugoid and short period"),
        Form("normal_accel_4th",
             tuple(RealRoot(f"inv_T_nz{i}") for i in range(1, 5)), _DEN4,
             description="seed Eq. 5: nz_ICR/dcc, fitted with Eq. 4"),
        Form("roll_rate", (), (RealRoot("inv_T_R"),), description="roll rate p/F_as"),
        Form("bank_angle", (), (Integrator(), RealRoot("inv_T_R")),
             description="bank angle phi/F_as"),
        Form("roll_full", (Quadratic("zeta_phi", "omega_phi"),), _lat_den(),
             description="bank angle phi/F_as with spiral, roll and Dutch roll",
             default_bounds={"inv_T_S": (-2.0, 10.0)}),
        Form("sideslip_full", tuple(RealRoot(f"inv_T_b{i}") for i in range(1, 4)), _lat_den(),
             description="sideslip beta/F_rp, same denominator as roll_full",
             default_bounds={"inv_T_S": (-2.0, 10.0)}),
    )
}


def suggest(name: str, valid: list[str] | tuple[str, ...]) -> str:
    """' (did you mean 'x'?)' or ''."""
    close = difflib.get_close_matches(name, list(valid), n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def get_form(form: str | Form) -> Form:
    """The registered form of that name (or ``form`` itself); FitError if unknown."""
    if isinstance(form, Form):
        return form
    if form not in FORMS:
        raise FitError(
            f"unknown LOES form {form!r}{suggest(form, list(FORMS))}; "
            f"valid forms: {', '.join(FORMS)}",
            key="form",
        )
    return FORMS[form]


def _poly(spec: Any, where: str) -> tuple[Factor, ...]:
    if spec is None:
        return ()
    if not isinstance(spec, Mapping):
        raise FitError(f"{where} must be a mapping with keys s, real, quadratic", key=where)
    unknown = set(spec) - {"s", "real", "quadratic"}
    if unknown:
        raise FitError(f"{where}: unknown key(s) {sorted(unknown)}; valid: s, real, quadratic",
                       key=where)
    n_s = spec.get("s", 0)
    if not isinstance(n_s, int) or n_s < 0:
        raise FitError(f"{where}.s must be a non-negative integer, got {n_s!r}", key=f"{where}.s")
    out: list[Factor] = [Integrator() for _ in range(n_s)]
    for a in spec.get("real", []) or []:
        if not isinstance(a, str):
            raise FitError(f"{where}.real entries are parameter names, got {a!r}",
                           key=f"{where}.real")
        out.append(RealRoot(a))
    for q in spec.get("quadratic", []) or []:
        if not (isinstance(q, list | tuple) and len(q) == 2 and all(isinstance(x, str) for x in q)):
            raise FitError(f"{where}.quadratic entries are [zeta_name, omega_name], got {q!r}",
                           key=f"{where}.quadratic")
        out.append(Quadratic(q[0], q[1]))
    return tuple(out)


def custom_form(name: str, spec: Mapping[str, Any]) -> Form:
    """A form from a plain mapping::

        {"numerator":   {"s": 0, "real": ["a1"], "quadratic": [["zeta_n", "omega_n"]]},
         "denominator": {"s": 1, "real": ["b1"], "quadratic": [["zeta", "omega"]]},
         "gain": "K", "delay": "tau",            # delay None: no delay term
         "rhp_zeros_expected": False,
         "bounds": {"b1": [-1, 10]}}             # optional default bounds

    All keys but ``denominator`` are optional (gain defaults to "K", delay to "tau").
    """
    if not isinstance(spec, Mapping):
        raise FitError(f"custom form {name!r} must be a mapping", key=name)
    unknown = set(spec) - {"numerator", "denominator", "gain", "delay", "rhp_zeros_expected",
                           "bounds", "description"}
    if unknown:
        raise FitError(f"custom form {name!r}: unknown key(s) {sorted(unknown)}", key=name)
    bounds = {k: (float(v[0]), float(v[1])) for k, v in (spec.get("bounds") or {}).items()}
    form = Form(
        name,
        _poly(spec.get("numerator"), f"{name}.numerator"),
        _poly(spec.get("denominator"), f"{name}.denominator"),
        gain=str(spec.get("gain", "K")),
        delay=None if spec.get("delay", "tau") is None else str(spec.get("delay", "tau")),
        description=str(spec.get("description", "custom form")),
        rhp_zeros_expected=bool(spec.get("rhp_zeros_expected", False)),
        default_bounds=bounds,
    )
    for k in bounds:
        if k not in form.param_names:
            raise FitError(f"custom form {name!r}: bounds for unknown parameter {k!r}"
                           f"{suggest(k, form.param_names)}", key=f"{name}.bounds")
    return form
