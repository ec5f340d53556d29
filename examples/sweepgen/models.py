"""Linear models of the simulated aircraft: column feel system, airframe, control system.

The airframe's dimensional derivatives are solved in closed form so that its modes and
1/T_theta2 are exactly the design values; :func:`eq4_truth` then reads every seed Eq. 4/5
parameter back from the state space itself.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import optimize, signal

from fqcheck.data.models import TransferFunctionModel

from .constants import DEG, G


@dataclass(frozen=True)
class FeelSystem:
    """Column feel system, position per force.

    delta/F = K_s w^2 e^(-T s) / (s^2 + 2 zeta w s + w^2)   [in/lb]

    K_s is the static gain (in/lb). Seed Eq. 6 writes K e^(-T s)/(...), so its
    K = K_s w^2 (``eq6_K``).
    """

    static_gain_in_per_lb: float
    omega: float
    zeta: float
    delay_s: float = 0.0

    @property
    def eq6_K(self) -> float:
        return self.static_gain_in_per_lb * self.omega**2

    def model(self) -> TransferFunctionModel:
        w = self.omega
        return TransferFunctionModel(
            (self.eq6_K,), (1.0, 2 * self.zeta * w, w * w), self.delay_s
        )


@dataclass(frozen=True)
class Airframe:
    """Design targets of a linear longitudinal airframe (stability axes, level flight).

    States x = [u (m/s), alpha (rad), q (rad/s), theta (rad)], input delta (the
    column in inches, or the elevator in deg), gust angle of attack alpha_g (rad):

        u'     = X_u u + X_a (alpha + alpha_g) - g theta
        alpha' = (Z_u u + Z_a (alpha + alpha_g) + Z_d delta) / V + q
        q'     = M_a (alpha + alpha_g) + M_q q + M_d delta
        theta' = q
        nz     = -(Z_u u + Z_a (alpha + alpha_g) + Z_d delta) / g   (incremental, g, up)

    with delta delayed by ``delay_s``. The derivatives are solved in closed form
    (:func:`derivatives`) so that the modes are exactly (omega_ph, zeta_ph) and
    (omega_sp, zeta_sp), and 1/T_theta2 is exact for Z_d = 0; X_a fixes
    1/T_theta1. M_d gives ``nz_per_unit`` g per input unit in the short-period
    quasi-steady state; Z_d = lever_m * M_d (tail lift, lever = k_y^2 / l_t).
    """

    V_tas_mps: float
    omega_sp: float
    zeta_sp: float
    inv_T_theta2: float
    omega_ph: float
    zeta_ph: float
    X_alpha: float  # m/s^2 per rad
    nz_per_unit: float  # g per input unit (short-period quasi-steady)
    delay_s: float = 0.0
    lever_m: float = 0.0

    def derivatives(self) -> dict[str, float]:
        return derivatives(self)


def _theta_zero_product(it1: float, it2: float) -> tuple[float, float]:
    return it1 + it2, it1 * it2


def derivatives(a: Airframe) -> dict[str, float]:
    """Derivatives with exact modes and exact 1/T_theta2 (also with tail lift Z_d).

    Z_d moves only the zeros, so the closed form of :func:`_derivatives` is
    re-solved with a corrected design 1/T_theta2 (fixed-point iteration) until
    the q/delta zero equals ``inv_T_theta2``.
    """
    it2 = a.inv_T_theta2
    d = _derivatives(a, it2)
    for _ in range(60):
        if not a.lever_m:
            break
        got = _theta2_zero(a, d)
        if abs(got - a.inv_T_theta2) < 1e-13:
            break
        it2 += a.inv_T_theta2 - got
        d = _derivatives(a, it2)
    return d


def _theta2_zero(a: Airframe, d: dict[str, float]) -> float:
    """1/T_theta2: minus the more negative zero of theta/delta, tail lift included."""
    V = a.V_tas_mps
    Xu, Xa, zu, za = d["X_u"], d["X_alpha"], d["Z_u"] / V, d["Z_alpha"] / V
    Md, zd = d["M_delta"], d["Z_delta"] / V
    # theta/delta numerator (Cramer's rule): Md (s - Xu)(s - za) - Md Xa zu + Ma zd (s - Xu)
    Ma = d["M_alpha"]
    num = np.polyadd(Md * np.polymul([1.0, -Xu], [1.0, -za]), [-Md * Xa * zu])
    num = np.polyadd(num, Ma * zd * np.array([1.0, -Xu]))
    r = np.roots(num)
    return float(-np.min(r.real))


def _derivatives(a: Airframe, it2_design: float) -> dict[str, float]:
    """Dimensional derivatives that give the airframe's design modes exactly.

    Characteristic polynomial s^4 + c3 s^3 + c2 s^2 + c1 s + c0 of the model in
    :class:`Airframe` (with Z_d = 0, theta zeros s^2 + a s + b):

        c3 = a - M_q,  c2 = -M_a - M_q a + b,  c1 = M_a X_u - M_q b,  c0 = M_a g z_u

    with z_u = Z_u / V, X_u + z_a = -a, X_u z_a - X_a z_u = b. Given the modes and
    1/T_theta2, 1/T_theta1 is found (brentq) so that X_a takes its design value.
    """
    c = np.polymul(
        [1.0, 2 * a.zeta_ph * a.omega_ph, a.omega_ph**2],
        [1.0, 2 * a.zeta_sp * a.omega_sp, a.omega_sp**2],
    )
    c3, c2, c1, c0 = c[1:]
    V = a.V_tas_mps

    def solve(it1: float) -> dict[str, float]:
        sa, pb = _theta_zero_product(it1, it2_design)
        Mq = sa - c3
        Ma = -c2 - Mq * sa + pb
        Xu = (c1 + Mq * pb) / Ma
        zu = c0 / (Ma * G)
        za = -sa - Xu
        Xa = (Xu * za - pb) / zu
        return {"X_u": Xu, "X_alpha": Xa, "Z_u": zu * V, "Z_alpha": za * V, "M_alpha": Ma,
                "M_q": Mq, "inv_T_theta1_design": it1}

    it1 = optimize.brentq(lambda x: solve(x)["X_alpha"] - a.X_alpha, 1e-5, 0.6, xtol=1e-14)
    d = solve(it1)
    d["M_delta"] = a.nz_per_unit * G * a.omega_sp**2 / (V * a.inv_T_theta2)
    d["Z_delta"] = a.lever_m * d["M_delta"]
    return d


AIRFRAME_OUTPUTS = ("q", "theta", "alpha", "nz", "V_tas")  # deg/s, deg, deg, g, m/s


def airframe_ss(a: Airframe) -> signal.StateSpace:
    """State space, inputs [delta, alpha_g (rad)], outputs AIRFRAME_OUTPUTS (incremental).

    The alpha output is the vane angle: body alpha plus the gust angle.
    """
    d = derivatives(a)
    V = a.V_tas_mps
    Xu, Xa, Zu, Za = d["X_u"], d["X_alpha"], d["Z_u"], d["Z_alpha"]
    Ma, Mq, Md, Zd = d["M_alpha"], d["M_q"], d["M_delta"], d["Z_delta"]
    A = np.array([
        [Xu, Xa, 0.0, -G],
        [Zu / V, Za / V, 1.0, 0.0],
        [0.0, Ma, Mq, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ])
    B = np.array([[0.0, Xa], [Zd / V, Za / V], [Md, Ma], [0.0, 0.0]])
    C = np.array([
        [0.0, 0.0, DEG, 0.0],
        [0.0, 0.0, 0.0, DEG],
        [0.0, DEG, 0.0, 0.0],
        [-Zu / G, -Za / G, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
    ])
    D = np.array([[0.0, 0.0], [0.0, 0.0], [0.0, DEG], [-Zd / G, -Za / G], [0.0, 0.0]])
    return signal.StateSpace(A, B, C, D)


def channel_tf(ss: signal.StateSpace, output: int, inp: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Transfer function (num, den) of one output of a state space, leading zeros trimmed."""
    num, den = signal.ss2tf(ss.A, ss.B, ss.C, ss.D, input=inp)
    n = np.asarray(num[output], dtype=float)
    n[np.abs(n) < 1e-12 * max(1.0, float(np.max(np.abs(n))))] = 0.0
    n = np.trim_zeros(n, "f")
    return n, np.asarray(den, dtype=float)


def second_order(root: complex) -> tuple[float, float]:
    """(omega, zeta) of a complex root of s^2 + 2 zeta omega s + omega^2."""
    w = abs(root)
    return float(w), float(-root.real / w)


def eq4_truth(a: Airframe) -> dict[str, float]:
    """Seed Eq. 4 parameters of q/delta and Eq. 5 zeros of nz/delta, exact from the model."""
    ss = airframe_ss(a)
    poles = np.linalg.eigvals(ss.A)
    poles = poles[np.argsort(np.abs(poles))]
    w_ph, z_ph = second_order(poles[0])
    w_sp, z_sp = second_order(poles[2])
    qn, _ = channel_tf(ss, 0)
    qz = np.roots(qn)
    qz = np.sort(qz[np.abs(qz) > 1e-9].real)[::-1]  # drop the zero at s = 0
    nn, _ = channel_tf(ss, 3)
    nz_zeros = np.roots(nn)
    V = a.V_tas_mps
    it2 = float(-qz[1])
    n_alpha = V / G * it2
    d = derivatives(a)
    out = {
        "K_q": float(qn[0]),
        "omega_ph": w_ph, "zeta_ph": z_ph,
        "omega_sp": w_sp, "zeta_sp": z_sp,
        "inv_T_theta1": float(-qz[0]), "inv_T_theta2": it2,
        "tau_s": a.delay_s,
        "n_alpha_g_per_rad": n_alpha,
        "CAP": w_sp**2 / n_alpha,
        "omega_sp_T_theta2": w_sp / it2,
        "K_nz": float(nn[0]),
        "inv_T_nz": sorted(float(-z.real) for z in nz_zeros),
        "nz_zeros_imag": sorted(float(abs(z.imag)) for z in nz_zeros),
    }
    out.update({f"deriv_{k}": float(v) for k, v in d.items()})
    return out


@dataclass(frozen=True)
class ControlSystem:
    """Column position (in) to elevator (deg): gearing e^(-T s) omega_a / (s + omega_a)."""

    gearing_deg_per_in: float
    omega_act: float
    delay_s: float = 0.0

    def model(self) -> TransferFunctionModel:
        return TransferFunctionModel((self.gearing_deg_per_in * self.omega_act,),
                                     (1.0, self.omega_act), self.delay_s)
