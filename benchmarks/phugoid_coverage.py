"""Do the phugoid fit's standard errors cover the truth as often as they say?

Known system: a pull-and-release whose pitch attitude after the release is the phugoid
(omega 0.09 rad/s, zeta 0.06) plus a slow trim drift, sampled at 50 Hz for 300 s; noise
(a) white, (b) coloured: a first-order (AR(1)) process with a correlation time of
``--tau`` s (default 3 s: turbulence and the short-period's own response in the residual),
(c) both, (d) gust: white noise through the phugoid itself (turbulence driving the
aircraft: noise resonant at the fitted frequency) over a little sensor noise. For each
noise ``--runs`` realisations (default 200, fixed seeds), the fit's omega_ph and zeta_ph
against the truth: the fraction inside the estimate +- 1.96 stated
standard errors (a 95 % interval should hold 95 %: a binomial 95 % band of +-3 % at 200
runs), and the ratio of the Monte Carlo scatter to the mean stated error.

    python benchmarks/phugoid_coverage.py [--runs N] [--tau S]
"""

from __future__ import annotations

import sys

import numpy as np
from scipy import signal

from fqcheck.loes import fit_phugoid

OMEGA, ZETA = 0.09, 0.06
RATE_HZ, LENGTH_S = 50.0, 300.0


def record(rng: np.random.Generator, noise: str, tau_s: float) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(0.0, LENGTH_S, 1.0 / RATE_HZ)
    wd = OMEGA * np.sqrt(1 - ZETA**2)
    y = np.exp(-ZETA * OMEGA * t) * (2.0 * np.cos(wd * t) + 0.5 * np.sin(wd * t))
    y += 0.3 - 0.002 * t
    n = np.zeros_like(t)
    if noise in ("white", "both"):
        n += 0.02 * rng.standard_normal(t.size)
    if noise == "gust":
        # turbulence driving the aircraft: white noise through the phugoid itself (resonant
        # at the fitted frequency), over 0.005 rad of sensor noise
        sys_ph = signal.lti([OMEGA**2], [1.0, 2 * ZETA * OMEGA, OMEGA**2])
        _, g, _ = signal.lsim(sys_ph, rng.standard_normal(t.size), t)
        n += 0.1 * g / np.std(g) + 0.005 * rng.standard_normal(t.size)
    if noise in ("coloured", "both"):
        a = np.exp(-1.0 / (RATE_HZ * tau_s))
        e = 0.02 * np.sqrt(1 - a * a) * rng.standard_normal(t.size)
        c = np.empty_like(t)
        c[0] = 0.02 * rng.standard_normal()
        for k in range(1, t.size):
            c[k] = a * c[k - 1] + e[k]
        n += c
    return t, y + n


def main() -> None:
    runs = int(sys.argv[sys.argv.index("--runs") + 1]) if "--runs" in sys.argv else 200
    tau_s = float(sys.argv[sys.argv.index("--tau") + 1]) if "--tau" in sys.argv else 3.0
    print(f"phugoid omega {OMEGA} rad/s, zeta {ZETA}; {LENGTH_S:g} s at {RATE_HZ:g} Hz; "
          f"{runs} runs per noise; coloured: AR(1), {tau_s:g} s")
    print(f"{'noise':>9s} {'omega: in 95 %':>15s} {'scatter/stated':>15s} "
          f"{'zeta: in 95 %':>14s} {'scatter/stated':>15s}")
    for noise in ("white", "coloured", "both", "gust"):
        rng = np.random.default_rng(20261224)
        z_w, z_z, e_w, e_z, s_w, s_z = [], [], [], [], [], []
        for _ in range(runs):
            t, y = record(rng, noise, tau_s)
            res = fit_phugoid(t, y, 0.0)
            z_w.append((res.omega_ph - OMEGA) / res.omega_ph_stderr)
            z_z.append((res.zeta_ph - ZETA) / res.zeta_ph_stderr)
            e_w.append(res.omega_ph - OMEGA)
            e_z.append(res.zeta_ph - ZETA)
            s_w.append(res.omega_ph_stderr)
            s_z.append(res.zeta_ph_stderr)
        cov_w = np.mean(np.abs(z_w) < 1.96)
        cov_z = np.mean(np.abs(z_z) < 1.96)
        print(f"{noise:>9s} {100 * cov_w:14.1f}% {np.std(e_w) / np.mean(s_w):15.2f} "
              f"{100 * cov_z:13.1f}% {np.std(e_z) / np.mean(s_z):15.2f}")


if __name__ == "__main__":
    main()
