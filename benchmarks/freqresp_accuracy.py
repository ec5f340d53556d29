"""Accuracy benchmark of the frequency-response stage against known systems.

Run: ``python benchmarks/freqresp_accuracy.py [--seeds N]``.

For three known systems (a short-period pitch-rate response, a 20 rad/s column
with zeta 0.41, a pure delay), each at three noise-and-turbulence levels, two
piloted-like sweeps of 100 s (50 Hz) are simulated and concatenated (two segments).
The table gives the RMS gain (dB) and phase (deg) error against the analytic
response on the grid points where *every* estimate's own coherence is >= 0.6 (the
intersection of their coherent bands, so no method chooses the points it is judged
on), for

* fqcheck's composite (default windows, 80 % overlap, Hann, band averaging),
* fqcheck's Local Polynomial Method (``lpm``, defaults),
* single-window ``scipy.signal.csd`` / ``welch`` H1 estimates (10, 20, 40 s windows,
  80 % overlap, Hann) with windows inside each sweep (never across the join, as
  fqcheck's), interpolated linearly (real and imaginary parts) to the same grid,

and the ratio estimate / best single window, the best chosen per case and per metric
(an oracle: no single window is best on every case). The former protocol's worst
ratio (composite coherence alone picks the points, scipy windows across the join) is
printed too. The sweep generator is written here (no dependency on
``examples/``); every random draw comes from a fixed seed.

Also printed (added for issue 3; the table above and its protocol are unchanged):

* the composite ratio on the subset omega >= 2 pi / 10 s, where every welch window
  holds one period or more (below it scipy's 10 s estimate is an interpolation
  between its DC and first bins: harmless for a response flat at low frequency --
  the column, the delay -- and wrong for one that is not; the composite refuses
  windows there, ``min_periods``);
* ORACLES that use the analytic truth (``freqresp_oracles.py``): the per-frequency best
  window chosen with the truth, convex / affine combinations of the windows fitted to
  the truth (smooth in log omega), and per-frequency convex / affine weights fitted on
  other realisations of the same case (``--seeds N``, default 6). If an oracle cannot
  reach 0.7 on a case, no combination of those windowed H1 estimates can;
* a MONTE CARLO check on the same other realisations: composite / best welch window
  with the errors pooled over the seeds, and the range of the per-seed ratios (one
  realisation of ~20-30 correlated points is a noisy basis for a ratio).

Run time about 25 s with the default 6 seeds (``--seeds 1``: about 8 s).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from scipy import signal

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import freqresp_oracles as orc

from fqcheck.data.models import TransferFunctionModel
from fqcheck.freqresp import composite, estimate, log_grid, lpm

FS = 50.0
SWEEP_S = 100.0
WELCH_WINDOWS_S = (10.0, 20.0, 40.0)
LEVELS = {  # (turbulence std, measurement-noise std) as fractions of the clean output std
    "low": (0.05, 0.02),
    "medium": (0.15, 0.05),
    "high": (0.35, 0.10),
}


def piloted_sweep(
    duration_s: float, fs: float, omega_lo: float, omega_hi: float, rng: np.random.Generator
) -> np.ndarray:
    """A pilot-like sweep: 3 s trim, two long cycles at omega_lo, then an exponential
    increase to omega_hi with a jittered frequency (+-15 %, slow), a jittered amplitude
    (+-25 %), a little pilot remnant (2 % white-ish noise) and 3 s of trim at the end."""
    n = round(duration_s * fs)
    t = np.arange(n) / fs
    t_trim = 3.0
    t_low = 2.0 * 2.0 * np.pi / omega_lo
    t_end = duration_s - t_trim
    omega = np.full(n, omega_lo)
    rising = t > t_trim + t_low
    frac = np.clip((t - t_trim - t_low) / (t_end - t_trim - t_low), 0.0, 1.0)
    omega[rising] = omega_lo * (omega_hi / omega_lo) ** frac[rising]

    def slow_noise(scale: float, corner_hz: float) -> np.ndarray:
        b, a = signal.butter(2, corner_hz / (fs / 2.0))
        x = signal.filtfilt(b, a, rng.standard_normal(n))
        return 1.0 + scale * x / np.std(x)

    omega = omega * np.clip(slow_noise(0.15, 0.05), 0.6, 1.4)
    phase = np.cumsum(omega) / fs
    amp = np.clip(slow_noise(0.25, 0.1), 0.3, 1.7) / (1.0 + 0.3 * np.log10(omega / omega_lo))
    u = amp * np.sin(phase)
    active = (t >= t_trim) & (t <= t_end)
    u = np.where(active, u, 0.0)
    # taper the start and end of the active part over 1 s (a pilot does not jump)
    ramp = np.clip(np.minimum(t - t_trim, t_end - t) / 1.0, 0.0, 1.0)
    u = u * ramp
    remnant = signal.lfilter(*signal.butter(1, 2.0 / (fs / 2.0)), rng.standard_normal(n))
    return np.asarray(u + 0.02 * remnant / np.std(remnant))


SYSTEMS = {
    "short period q": (
        TransferFunctionModel((2.0, 1.4), (1.0, 2 * 0.6 * 1.5, 1.5**2), 0.1),
        (0.3, 12.0),
    ),
    "column 20 rad/s": (
        TransferFunctionModel((400.0,), (1.0, 2 * 0.41 * 20.0, 400.0), 0.0),
        (0.5, 40.0),
    ),
    "pure delay 0.1 s": (TransferFunctionModel((1.0,), (1.0,), 0.1), (0.3, 20.0)),
}


def record(model: TransferFunctionModel, band: tuple[float, float], level: str, seed: int):
    rng = np.random.default_rng(seed)
    turb, noise = LEVELS[level]
    us, ys = [], []
    for _ in range(2):
        u = piloted_sweep(SWEEP_S, FS, band[0], band[1], rng)
        t = np.arange(len(u)) / FS
        y = model.simulate(t, u)
        sy = np.std(y)
        # turbulence: white noise through a first-order gust filter, corner 1 rad/s
        b, a = signal.bilinear([1.0], [1.0, 1.0], FS)
        d = signal.lfilter(b, a, rng.standard_normal(len(u)))
        y = y + turb * sy * d / np.std(d) + noise * sy * rng.standard_normal(len(u))
        us.append(u)
        ys.append(y)
    n = len(us[0])
    return np.concatenate(us), np.concatenate(ys), ((0, n), (n, 2 * n))


def welch_h1(
    u: np.ndarray, y: np.ndarray, window_s: float, omega: np.ndarray, segs
) -> tuple[np.ndarray, np.ndarray]:
    """scipy H1 and coherence, windows inside each segment (spectra averaged over the
    segments by their window counts), interpolated linearly (re, im) to ``omega``."""
    n = round(window_s * FS)
    step = n - int(0.8 * n)
    acc = [0.0, 0.0, 0.0]
    count = 0
    for a, b in segs:
        k = (b - a - n) // step + 1
        f, pxy = signal.csd(u[a:b], y[a:b], FS, window="hann", nperseg=n, noverlap=n - step)
        _, pxx = signal.welch(u[a:b], FS, window="hann", nperseg=n, noverlap=n - step)
        _, pyy = signal.welch(y[a:b], FS, window="hann", nperseg=n, noverlap=n - step)
        acc = [acc[0] + k * pxy, acc[1] + k * pxx, acc[2] + k * pyy]
        count += k
    pxy, pxx, pyy = (x / count for x in acc)
    h = pxy / pxx
    g2 = np.abs(pxy) ** 2 / (pxx * pyy)
    w = 2 * np.pi * f
    H = np.interp(omega, w, h.real) + 1j * np.interp(omega, w, h.imag)
    return np.asarray(H), np.asarray(np.interp(omega, w, g2))


def rms_errors(H: np.ndarray, H_true: np.ndarray, mask: np.ndarray) -> tuple[float, float]:
    ratio = H[mask] / H_true[mask]
    gain = 20 * np.log10(np.abs(ratio))
    phase = np.degrees(np.angle(ratio))
    return float(np.sqrt(np.mean(gain**2))), float(np.sqrt(np.mean(phase**2)))


def case(model: TransferFunctionModel, band: tuple[float, float], level: str, seed: int) -> dict:
    """Every estimate of one simulated record and the protocol's mask."""
    u, y, segs = record(model, band, level, seed)
    omega = log_grid(band[0], band[1], 30)
    est = {
        "composite": composite(u, y, FS, omega, None, 0.8, segments=segs),
        "lpm": lpm(u, y, FS, omega, segments=segs),
    }
    singles = [welch_h1(u, y, w, omega, segs) for w in WELCH_WINDOWS_S]
    mask = np.logical_and.reduce(
        [fr.coherence >= 0.6 for fr in est.values()] + [g2 >= 0.6 for _, g2 in singles]
    )
    wins = est["composite"].method["windows_s"]
    own = [estimate(u, y, FS, omega, w, 0.8, segments=segs).H for w in wins]  # type: ignore[union-attr]
    return {
        "omega": omega,
        "H_true": model.evaluate(omega),
        "est": est,
        "singles": singles,
        "own": own,
        "mask": mask,
    }


def main() -> int:
    n_seeds = int(sys.argv[sys.argv.index("--seeds") + 1]) if "--seeds" in sys.argv else 6
    t0 = time.time()
    names = ("composite", "lpm")
    header = (
        f"{'system':17s} {'level':7s} {'pts':>4s} | "
        + " | ".join(f"{n:>13s}" for n in names)
        + " | "
        + " | ".join(f"{f'welch {w:.0f} s':>13s}" for w in WELCH_WINDOWS_S)
        + " | "
        + " | ".join(f"{f'{n} ratio':>15s}" for n in names)
    )
    print(
        "RMS error vs analytic response, gain dB / phase deg, on the points where EVERY "
        "estimate's own coherence is >= 0.6"
    )
    print(header)
    print("-" * len(header))
    worst = dict.fromkeys(names, 0.0)
    worst_old = 0.0
    held_ratios: list[tuple[int, float, float]] = []
    seed = 1
    cases = []
    for sys_name, (model, band) in SYSTEMS.items():
        for level in LEVELS:
            c = case(model, band, level, seed)
            c["name"], c["level"], c["model"], c["band"], c["seed"] = (
                sys_name,
                level,
                model,
                band,
                seed,
            )
            cases.append(c)
            seed += 1
            est, singles, mask, H_true = c["est"], c["singles"], c["mask"], c["H_true"]
            errs = {n: rms_errors(fr.H, H_true, mask) for n, fr in est.items()}
            s_err = [rms_errors(H, H_true, mask) for H, _ in singles]
            best_g = min(e[0] for e in s_err)
            best_p = min(e[1] for e in s_err)
            ratios = {n: (e[0] / best_g, e[1] / best_p) for n, e in errs.items()}
            c["best"] = (best_g, best_p)
            for n in names:
                worst[n] = max(worst[n], *ratios[n])
            # the former protocol: composite coherence alone chooses the points
            old = est["composite"].coherence >= 0.6
            c_old = rms_errors(est["composite"].H, H_true, old)
            s_old = [rms_errors(H, H_true, old) for H, _ in singles]
            worst_old = max(
                worst_old,
                c_old[0] / min(e[0] for e in s_old),
                c_old[1] / min(e[1] for e in s_old),
            )
            # a variant: only where every welch window holds one period or more
            held = mask & (c["omega"] >= 2.0 * np.pi / min(WELCH_WINDOWS_S))
            c_held = rms_errors(est["composite"].H, H_true, held)
            s_held = [rms_errors(H, H_true, held) for H, _ in singles]
            held_ratios.append(
                (
                    int(held.sum()),
                    c_held[0] / min(e[0] for e in s_held),
                    c_held[1] / min(e[1] for e in s_held),
                )
            )
            print(
                f"{sys_name:17s} {level:7s} {int(mask.sum()):4d} | "
                + " | ".join(f"{errs[n][0]:5.2f} / {errs[n][1]:5.2f}" for n in names)
                + " | "
                + " | ".join(f"{e[0]:5.2f} / {e[1]:5.2f}" for e in s_err)
                + " | "
                + " | ".join(f"{ratios[n][0]:6.2f} / {ratios[n][1]:5.2f}" for n in names)
            )
    for n in names:
        print(f"worst ratio {n} / best single window: {worst[n]:.2f} (goal <= 0.70)")
    print(f"(composite, former protocol -- its own coherence picks the points: {worst_old:.2f})")
    print(
        "(composite ratio where every welch window holds >= 1 period, omega >= 2 pi / 10 s;"
        " points, gain / phase per case: "
        + ", ".join(f"{k} {g:.2f}/{p:.2f}" for k, g, p in held_ratios)
        + ")"
    )
    print(f"windows: default_windows of the record; elapsed {time.time() - t0:.1f} s")
    oracles(cases, n_seeds)
    print(f"elapsed {time.time() - t0:.1f} s")
    return 0


def _sets(c: dict) -> dict[str, list[np.ndarray]]:
    m = c["mask"]
    own = [H[m] for H in c["own"]]
    welch = [H[m] for H, _ in c["singles"]]
    return {"F": own, "W": welch, "FW": own + welch}


ORACLE_COLUMNS = (
    ("composite", "fqcheck's composite (the table above)"),
    ("best F", "best single fqcheck window of the composite's set (F), chosen per metric"),
    ("select F", "per-frequency best of F (in sample)"),
    ("select W", "per-frequency best of the welch windows W (in sample)"),
    ("select FW", "per-frequency best of F and W (in sample)"),
    ("convex4 FW", "convex weights, 4 hat functions of log omega, F and W (in sample)"),
    ("affine4 F", "affine weights (any sign, sum 1), 4 hats, F (in sample; overfits)"),
    ("trained cvx", "per-frequency convex weights of F and W fitted on other seeds"),
    ("trained aff", "per-frequency affine weights of F and W fitted on other seeds"),
)


def oracles(cases: list[dict], n_seeds: int) -> None:
    """Oracle table (ratios to the best welch window per case and metric) and the
    Monte Carlo check of how much one realisation's ratio can be trusted."""
    print()
    print("ORACLES (they use the analytic truth; bounds on what a composite of windowed H1")
    print("estimates could reach, not methods). Ratio to the best welch window, gain / phase,")
    print("on the same points as the table above. F = fqcheck single windows of the")
    print("composite's set (estimate(), band-averaged), W = welch 10/20/40 s.")
    for key, text in ORACLE_COLUMNS:
        print(f"  {key:12s} {text}")
    print(f"  trained: fitted on {n_seeds} other seeds of the same system and level")
    header = f"{'system':17s} {'level':7s} | " + " | ".join(f"{k:>13s}" for k, _ in ORACLE_COLUMNS)
    print(header)
    print("-" * len(header))
    worst = dict.fromkeys([k for k, _ in ORACLE_COLUMNS], 0.0)
    mc_rows = []
    for c in cases:
        m = c["mask"]
        H = c["H_true"][m]
        om = c["omega"][m]
        sets = _sets(c)
        bg, bp = c["best"]
        res: dict[str, tuple[float, float]] = {}
        res["composite"] = orc.rms_db_deg(orc.log_error(c["est"]["composite"].H[m], H))
        own_errs = [orc.rms_db_deg(orc.log_error(E, H)) for E in sets["F"]]
        res["best F"] = (min(e[0] for e in own_errs), min(e[1] for e in own_errs))
        for s in ("F", "W", "FW"):
            res[f"select {s}"] = orc.select_rms(sets[s], H)
        wts = tuple(orc.smooth_weights(sets["FW"], H, om, 4, True, m_) for m_ in ("gain", "phase"))
        res["convex4 FW"] = orc.weighted_rms(sets["FW"], H, wts)  # type: ignore[arg-type]
        wts = tuple(orc.smooth_weights(sets["F"], H, om, 4, False, m_) for m_ in ("gain", "phase"))
        res["affine4 F"] = orc.weighted_rms(sets["F"], H, wts)  # type: ignore[arg-type]
        # other realisations of the same case
        train = []
        for s in range(n_seeds):
            t = case(c["model"], c["band"], c["level"], 1000 * c["seed"] + s)
            full = t["own"] + [Hs for Hs, _ in t["singles"]]
            train.append((full, t["H_true"], t["mask"]))
            mc_rows.append((c["name"], c["level"], t))
        n = len(c["omega"])
        full = [*c["own"], *(Hs for Hs, _ in c["singles"])]
        for label, convex in (("trained cvx", True), ("trained aff", False)):
            wts = tuple(orc.pointwise_weights(train, n, convex, m_) for m_ in ("gain", "phase"))
            res[label] = orc.weighted_rms([E[m] for E in full], H, (wts[0][:, m], wts[1][:, m]))
        ratios = {k: (v[0] / bg, v[1] / bp) for k, v in res.items()}
        for k, r in ratios.items():
            worst[k] = max(worst[k], *r)
        print(
            f"{c['name']:17s} {c['level']:7s} | "
            + " | ".join(f"{ratios[k][0]:5.2f} / {ratios[k][1]:5.2f}" for k, _ in ORACLE_COLUMNS)
        )
    print(
        f"{'worst ratio':25s} | "
        + " | ".join(f"{worst[k]:13.2f}" for k, _ in ORACLE_COLUMNS)
        + "   (goal <= 0.70)"
    )
    monte_carlo(cases, mc_rows, n_seeds)


def _full(t: dict) -> list[np.ndarray]:
    return [*t["own"], *(Hs for Hs, _ in t["singles"])]


def monte_carlo(cases: list[dict], rows: list, n_seeds: int) -> None:
    """Ratios to the best welch window over n_seeds other realisations of every case,
    the errors pooled over the seeds (the best window is the one with the least pooled
    error), for the composite and two oracles: the per-frequency best of F and W (in
    sample) and per-frequency convex weights of F and W fitted on the other seeds
    (leave one out). Also the range of the composite's per-seed ratios (how far one
    realisation -- the table above -- can be from the expected ratio)."""
    print()
    print(
        f"MONTE CARLO over {n_seeds} other seeds per case (same protocol per seed): ratio "
        "to the best welch window, errors pooled over the seeds"
    )
    header = (
        f"{'system':17s} {'level':7s} | {'composite':>13s} | {'select FW':>13s} | "
        f"{'trained cvx':>13s} | {'comp. per-seed gain':>19s} | {'per-seed phase':>14s} | "
        "pooled best window (g / p)"
    )
    print(header)
    print("-" * len(header))
    worst = np.zeros(3)
    for c in cases:
        mine = [t for name, level, t in rows if name == c["name"] and level == c["level"]]
        sq = np.zeros((3, 2))  # composite, select FW, trained convex (leave one out)
        sq_w = np.zeros((len(WELCH_WINDOWS_S), 2))
        npts = 0
        per_seed = []
        for i, t in enumerate(mine):
            m, H = t["mask"], t["H_true"][t["mask"]]
            full = [E[m] for E in _full(t)]
            others = [(_full(o), o["H_true"], o["mask"]) for j, o in enumerate(mine) if j != i]
            n = len(t["omega"])
            wts = tuple(orc.pointwise_weights(others, n, True, m_) for m_ in ("gain", "phase"))
            e = np.array(
                [
                    orc.rms_db_deg(orc.log_error(t["est"]["composite"].H[m], H)),
                    orc.select_rms(full, H),
                    orc.weighted_rms(full, H, (wts[0][:, m], wts[1][:, m])),
                ]
            )
            e_w = np.array([orc.rms_db_deg(orc.log_error(Hs[m], H)) for Hs, _ in t["singles"]])
            k = int(m.sum())
            sq += k * e**2
            sq_w += k * e_w**2
            npts += k
            per_seed.append(e[0] / e_w.min(axis=0))
        pooled_w = np.sqrt(sq_w / npts)
        best = pooled_w.min(axis=0)
        ratio = np.sqrt(sq / npts) / best[None, :]
        worst = np.maximum(worst, ratio.max(axis=1))
        ps = np.array(per_seed)
        wins = [f"{WELCH_WINDOWS_S[i]:.0f} s" for i in pooled_w.argmin(axis=0)]
        print(
            f"{c['name']:17s} {c['level']:7s} | "
            + " | ".join(f"{r[0]:5.2f} / {r[1]:5.2f}" for r in ratio)
            + f" | {ps[:, 0].min():11.2f} - {ps[:, 0].max():5.2f} | "
            f"{ps[:, 1].min():6.2f} - {ps[:, 1].max():5.2f} | "
            f"{best[0]:.2f} ({wins[0]}) / {best[1]:.2f} ({wins[1]})"
        )
    print(f"{'worst ratio':25s} | " + " | ".join(f"{w:13.2f}" for w in worst) + "   (goal <= 0.70)")


if __name__ == "__main__":
    raise SystemExit(main())
