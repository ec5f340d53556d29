"""Plain inputs and options of every criterion (no spec needed).

A criterion is called as ``evaluate(inputs, options, boundaries, id)``:

- ``CriterionInputs.params``: LOES parameter values and stderrs, ``{name: (value, stderr)}``
  (a bare number means the stderr is unknown). Names as in the LOES forms: ``K, zeta, omega,
  tau``; ``zeta_sp, omega_sp, inv_T_theta2, tau``; ``zeta_ph, omega_ph``; roll ``inv_T_R,
  inv_T_S, zeta_d, omega_d``.
- ``CriterionInputs.response``: a frequency response (omega rad/s, complex H, coherence) of
  pitch rate or pitch attitude to the inceptor, for ``bandwidth`` and ``phase_rate``.
- ``CriterionInputs.V_tas_mps`` (true airspeed) and/or a measured ``n_alpha`` (g/rad) for CAP.
- ``CriterionInputs.mismatch``: HOS/LOES mismatch arrays for ``muad``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from types import MappingProxyType

import numpy as np

from fqcheck.errors import DataError, SpecError

CATEGORIES = ("A", "B", "C")
#: Aircraft classes (MIL-F-8785C 1.3): II-C carrier-based, II-L land-based; plain II where
#: the tables do not tell them apart.
CLASSES = ("I", "II", "II-C", "II-L", "III", "IV")
#: Flight phases and their categories (MIL-F-8785C 1.3.2; the same codes in MIL-STD-1797A).
FLIGHT_PHASES = {
    "CO": "A", "GA": "A", "WD": "A", "AR": "A", "RC": "A", "RR": "A", "TF": "A", "AS": "A",
    "FF": "A",
    "CL": "B", "CR": "B", "LO": "B", "RT": "B", "D": "B", "ED": "B", "DE": "B", "AD": "B",
    "TO": "C", "CT": "C", "PA": "C", "WO": "C", "L": "C",
}
RESPONSE_TYPES = ("rate", "attitude")
STANDARDS = ("MIL-STD-1797A", "MIL-F-8785C")


def _vector(name: str, a: object, dtype: type) -> np.ndarray:
    try:
        arr: np.ndarray = np.array(a, dtype=dtype).reshape(-1)
    except (TypeError, ValueError) as exc:
        raise DataError(f"must be a numeric array ({exc})", key=name) from None
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class FrequencyData:
    """A frequency response for the bandwidth-type criteria.

    ``output`` says what H is the response of: ``"q"`` (pitch rate; attitude is then
    theta/F = (q/F)/(j omega)) or ``"theta"`` (pitch attitude).
    """

    omega: np.ndarray
    H: np.ndarray
    coherence: np.ndarray | None = None
    output: str = "q"
    random_error: np.ndarray | None = None  # normalised random error eps_r of |H| (NaN: unknown)

    def __post_init__(self) -> None:
        omega = _vector("response.omega", self.omega, float)
        H = _vector("response.H", self.H, complex)
        if len(H) != len(omega):
            raise DataError(f"has {len(H)} points, omega has {len(omega)}", key="response.H")
        if len(omega) > 1 and np.any(np.diff(omega) <= 0):
            raise DataError("must be strictly increasing", key="response.omega")
        if np.any(omega <= 0):
            raise DataError("must be positive (rad/s)", key="response.omega")
        object.__setattr__(self, "omega", omega)
        object.__setattr__(self, "H", H)
        if self.coherence is not None:
            coh = _vector("response.coherence", self.coherence, float)
            if len(coh) != len(omega):
                raise DataError(
                    f"has {len(coh)} points, omega has {len(omega)}", key="response.coherence"
                )
            object.__setattr__(self, "coherence", coh)
        if self.random_error is not None:
            eps = _vector("response.random_error", self.random_error, float)
            if len(eps) != len(omega):
                raise DataError(
                    f"has {len(eps)} points, omega has {len(omega)}", key="response.random_error"
                )
            object.__setattr__(self, "random_error", eps)
        if self.output not in ("q", "theta"):
            raise DataError(f"must be 'q' or 'theta', got {self.output!r}", key="response.output")

    def attitude(self) -> np.ndarray:
        """theta/F: H itself, or (q/F)/(j omega)."""
        if self.output == "theta":
            return self.H
        return np.asarray(self.H / (1j * self.omega))


@dataclass(frozen=True)
class Mismatch:
    """HOS/LOES mismatch: gain in dB and phase in deg at omega (rad/s), with the measured
    response's coherence and normalised random error at those points (None: not given,
    the mismatch is taken as exact) and the whole grid the points came from
    (``grid_omega``: coherent or not, for the band's coverage)."""

    omega: np.ndarray
    dgain_db: np.ndarray
    dphase_deg: np.ndarray
    coherence: np.ndarray | None = None
    random_error: np.ndarray | None = None
    grid_omega: np.ndarray | None = None

    def __post_init__(self) -> None:
        omega = _vector("mismatch.omega", self.omega, float)
        if self.grid_omega is not None:
            object.__setattr__(self, "grid_omega",
                               _vector("mismatch.grid_omega", self.grid_omega, float))
        for name in ("coherence", "random_error"):
            if getattr(self, name) is None:
                continue
            arr = _vector(f"mismatch.{name}", getattr(self, name), float)
            if len(arr) != len(omega):
                raise DataError(
                    f"has {len(arr)} points, omega has {len(omega)}", key=f"mismatch.{name}"
                )
            object.__setattr__(self, name, arr)
        for name in ("dgain_db", "dphase_deg"):
            arr = _vector(f"mismatch.{name}", getattr(self, name), float)
            if len(arr) != len(omega):
                raise DataError(
                    f"has {len(arr)} points, omega has {len(omega)}", key=f"mismatch.{name}"
                )
            object.__setattr__(self, name, arr)
        object.__setattr__(self, "omega", omega)


def _param(name: str, v: object) -> tuple[float, float]:
    if isinstance(v, tuple | list):
        if len(v) != 2:
            raise DataError("must be a number or (value, stderr)", key=f"params.{name}")
        value, stderr = v
    else:
        value, stderr = v, math.nan
    try:
        value_f = float(value)
        stderr_f = math.nan if stderr is None else float(stderr)
    except (TypeError, ValueError):
        raise DataError(f"not a number: {v!r}", key=f"params.{name}") from None
    return value_f, stderr_f


@dataclass(frozen=True)
class CriterionInputs:
    """Everything a criterion may read; each criterion uses what it needs.

    ``n_alpha`` is a measured nz/alpha in g/rad as (value, stderr); otherwise CAP computes
    n/alpha = (V_tas/g)(1/T_theta2) from ``V_tas_mps`` and ``params['inv_T_theta2']``.
    ``subject``/``subject_kind`` name the fit or response; ``label`` names the flight
    condition on charts.
    """

    params: Mapping[str, object] = field(default_factory=dict)
    # the parameters' covariance: (names, matrix); a fixed parameter has zero variance, a
    # free one whose error is not known NaN. None: independent, from the stderrs.
    param_covariance: tuple[tuple[str, ...], np.ndarray] | None = None
    response: FrequencyData | None = None
    V_tas_mps: float | None = None
    n_alpha: tuple[float, float] | float | None = None
    mismatch: Mismatch | None = None
    subject: str = ""
    subject_kind: str = "fit"
    label: str = ""

    def __post_init__(self) -> None:
        clean = {str(k): _param(str(k), v) for k, v in self.params.items()}
        object.__setattr__(self, "params", MappingProxyType(clean))
        if self.V_tas_mps is not None:
            try:
                v = float(self.V_tas_mps)
            except (TypeError, ValueError):
                raise DataError(f"not a number: {self.V_tas_mps!r}", key="V_tas_mps") from None
            if not v > 0:
                raise DataError(f"must be positive, got {v}", key="V_tas_mps")
            object.__setattr__(self, "V_tas_mps", v)
        if self.n_alpha is not None:
            object.__setattr__(self, "n_alpha", _param("n_alpha", self.n_alpha))

    def value(self, name: str) -> float | None:
        p = self.params.get(name)
        return None if p is None else p[0]  # type: ignore[index]

    def stderr(self, name: str) -> float:
        p = self.params.get(name)
        return math.nan if p is None else p[1]  # type: ignore[index]


@dataclass(frozen=True)
class Options:
    """Criterion options: flight-phase ``category`` (A, B, C), ``aircraft_class`` (I, II,
    II-C, II-L, III, IV), ``flight_phase`` (a code of ``FLIGHT_PHASES``, or None; it must
    lie in ``category``), ``standard`` (the edition whose boundaries are used when the
    caller gives none), ``required_level`` (1-3), ``coherence_threshold`` (bandwidth, phase
    rate; gamma^2), ``response_type`` ("rate": w_BW = lesser of gain and phase bandwidth;
    "attitude": phase bandwidth), ``muad_band`` (rad/s), ``neal_smith_omega_bw`` (rad/s;
    None: from the boundary set for the category), ``pilot_delay_s`` (Neal-Smith pilot
    delay) and ``enforce_unverified`` (a check on an unverified boundary counts instead of
    being advisory).
    """

    category: str = "A"
    aircraft_class: str = "I"
    required_level: int = 1
    coherence_threshold: float = 0.6
    response_type: str = "rate"
    muad_band: tuple[float, float] = (0.1, 10.0)
    neal_smith_omega_bw: float | None = None
    pilot_delay_s: float = 0.3
    flight_phase: str | None = None
    standard: str = "MIL-STD-1797A"
    enforce_unverified: bool = False

    def __post_init__(self) -> None:
        cat = str(self.category).upper()
        if cat not in CATEGORIES:
            raise SpecError(f"must be one of A, B, C, got {self.category!r}", key="category")
        object.__setattr__(self, "category", cat)
        cls = str(self.aircraft_class).upper()
        if cls not in CLASSES:
            raise SpecError(
                f"must be one of {', '.join(CLASSES)}, got {self.aircraft_class!r}",
                key="aircraft_class",
            )
        object.__setattr__(self, "aircraft_class", cls)
        if self.flight_phase is not None:
            phase = str(self.flight_phase).upper()
            if phase not in FLIGHT_PHASES:
                raise SpecError(f"must be one of {', '.join(FLIGHT_PHASES)}, got "
                                f"{self.flight_phase!r}", key="flight_phase")
            if FLIGHT_PHASES[phase] != cat:
                raise SpecError(f"flight phase {phase} is Category {FLIGHT_PHASES[phase]}, "
                                f"not {cat}", key="flight_phase")
            object.__setattr__(self, "flight_phase", phase)
        if self.standard not in STANDARDS:
            raise SpecError(f"must be one of {', '.join(STANDARDS)}, got {self.standard!r}",
                            key="standard")
        if not isinstance(self.enforce_unverified, bool):
            raise SpecError(f"must be true or false, got {self.enforce_unverified!r}",
                            key="enforce_unverified")
        if self.required_level not in (1, 2, 3) or isinstance(self.required_level, bool):
            raise SpecError(
                f"must be 1, 2 or 3, got {self.required_level!r}", key="required_level"
            )
        for name in ("coherence_threshold", "pilot_delay_s", "neal_smith_omega_bw"):
            v = getattr(self, name)
            if v is not None and (isinstance(v, bool) or not isinstance(v, int | float)):
                raise SpecError(f"must be a number, got {v!r}", key=name)
            if v is not None and not math.isfinite(v):
                raise SpecError(f"must be a finite number, got {v!r}", key=name)
        if not (isinstance(self.muad_band, list | tuple) and all(
                isinstance(b, int | float) and not isinstance(b, bool) and math.isfinite(b)
                for b in self.muad_band)):
            raise SpecError("must be [low, high] rad/s with 0 < low < high", key="muad_band")
        if not 0.0 <= float(self.coherence_threshold) <= 1.0:
            raise SpecError("must lie in [0, 1]", key="coherence_threshold")
        if self.response_type not in RESPONSE_TYPES:
            raise SpecError(
                f"must be 'rate' or 'attitude', got {self.response_type!r}", key="response_type"
            )
        band = tuple(float(b) for b in self.muad_band)
        if len(band) != 2 or not 0 < band[0] < band[1]:
            raise SpecError("must be [low, high] rad/s with 0 < low < high", key="muad_band")
        object.__setattr__(self, "muad_band", band)
        if self.neal_smith_omega_bw is not None and not float(self.neal_smith_omega_bw) > 0:
            raise SpecError("must be positive (rad/s)", key="neal_smith_omega_bw")
        if not float(self.pilot_delay_s) >= 0:
            raise SpecError("must be >= 0 (s)", key="pilot_delay_s")

    @classmethod
    def from_mapping(cls, m: Mapping[str, object]) -> Options:
        """Options from a plain mapping; unknown keys raise SpecError naming the key."""
        known = {f.name for f in fields(cls)}
        for k in m:
            if k not in known:
                raise SpecError(
                    f"unknown criterion option (known: {', '.join(sorted(known))})", key=str(k)
                )
        return cls(**m)  # type: ignore[arg-type]
