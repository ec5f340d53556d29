"""Speed of ``identify`` on the 12 responses of ``specs/717_column.yaml``.

Run: ``python benchmarks/freqresp_speed.py`` (about 30 s).

Each response is identified on the grid the pipeline uses (log grid at 30 points per
decade over the default band, plus the 20 cost points of each fit inserted exactly, so
the grid is not uniform in log). Reported per response, min of ``REPEATS`` runs (the
machine is shared; the minimum is the least disturbed run):

* ``now``: ``identify`` (H1 composite) as it is,
* ``lpm``: ``identify(method="lpm")``,
* ``before``: the composite of commit ``BASELINE`` (direct DFT by einsum), loaded from
  git into this process (skipped when git or the commit is not available),
* ``nufft``: ``identify`` with the off-grid transform done by a type-2 NUFFT (FINUFFT,
  the project's transform until it was dropped as a dependency) at a tolerance every
  FINUFFT release accepts for these lengths (1e-11); skipped when finufft is not
  installed. This is the figure that decided whether FINUFFT earns its place,
* ``scipy``: ``scipy.signal.csd`` + two ``welch`` calls per window length (same windows,
  80 % overlap, FFT bins only: no exact grid, no band averaging) -- a reference floor.

BLAS is held to one thread (``OPENBLAS_NUM_THREADS=1``) before numpy is imported.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import importlib.util
import subprocess
import sys
import tempfile
import time
from functools import partial
from pathlib import Path
from types import ModuleType

import numpy as np
from scipy import signal

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from fqcheck import freqresp, pipeline  # noqa: E402

BASELINE = "379909c"
REPEATS = 5


def _baseline() -> ModuleType | None:
    """The composite module of BASELINE, importing the spectra module of BASELINE."""
    try:
        src = {
            f: subprocess.run(
                ["git", "-C", str(ROOT), "show", f"{BASELINE}:fqcheck/freqresp/{f}.py"],
                check=True,
                capture_output=True,
                text=True,
            ).stdout
            for f in ("spectra", "composite")
        }
    except (OSError, subprocess.CalledProcessError):
        return None
    tmp = Path(tempfile.mkdtemp())
    (tmp / "baseline_spectra.py").write_text(src["spectra"])
    (tmp / "baseline_composite.py").write_text(
        src["composite"].replace("fqcheck.freqresp.spectra", "baseline_spectra")
    )
    sys.path.insert(0, str(tmp))
    spec = importlib.util.spec_from_file_location(
        "baseline_composite", tmp / "baseline_composite.py"
    )
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _best(fn, repeats: int = REPEATS) -> float:
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return float(best)


def _nufft_transform() -> object | None:
    """A drop-in for the off-grid branch of ``spectra.dft`` by FINUFFT, or None."""
    try:
        import finufft  # type: ignore[import-not-found]
    except ImportError:
        return None

    def transform(x: np.ndarray, dt: float, omega: np.ndarray) -> np.ndarray:
        n = x.shape[-1]
        xj = np.mod(omega * dt + np.pi, 2.0 * np.pi) - np.pi
        c = np.ascontiguousarray(x, dtype=complex)
        f = finufft.nufft1d2(xj, c, isign=-1, eps=1e-11, modeord=0, nthreads=1)
        return np.asarray(f * np.exp(-1j * (n // 2) * xj))

    return transform


def _scipy(u: np.ndarray, y: np.ndarray, fs: float, windows: list[float], segs) -> None:
    for w in windows:
        n = round(w * fs)
        for a, b in segs:
            if b - a < n:
                continue
            signal.csd(u[a:b], y[a:b], fs, window="hann", nperseg=n, noverlap=int(0.8 * n))
            signal.welch(u[a:b], fs, window="hann", nperseg=n, noverlap=int(0.8 * n))
            signal.welch(y[a:b], fs, window="hann", nperseg=n, noverlap=int(0.8 * n))


def main() -> int:
    spec = pipeline.load(ROOT / "specs" / "717_column.yaml")
    data = pipeline.datasets.load(spec)
    base = _baseline()
    spectra_module = importlib.import_module("fqcheck.freqresp.spectra")
    exact = spectra_module._direct
    nufft = _nufft_transform()
    print(f"identify on specs/717_column.yaml, min of {REPEATS} runs, s per response")
    print(
        f"{'response':18s} {'pts':>4s} {'now':>7s} {'lpm':>7s} {'before':>7s} "
        f"{'nufft':>7s} {'scipy':>7s}"
    )
    rows = []
    for rid, r in spec.responses.items():
        h = data.histories[r.dataset]
        assert r.input is not None and r.output is not None
        longest = max(b - a for a, b in h.segments) / h.sample_rate_hz
        band = freqresp.default_band(h.sample_rate_hz, h.duration_s, longest)
        omega = pipeline.responses.grid(spec, rid, band)
        inp, out = r.input, r.output
        fr = freqresp.identify(h, inp, out, omega=omega)  # warm-up (imports, caches)
        t_now = _best(lambda h=h, i=inp, o=out, w=omega: freqresp.identify(h, i, o, omega=w))
        t_lpm = _best(
            lambda h=h, i=inp, o=out, w=omega: freqresp.identify(h, i, o, omega=w, method="lpm")
        )
        windows = [float(x) for x in fr.method["windows_s"]]  # type: ignore[union-attr]
        u, y, fs, segs = h[inp], h[out], h.sample_rate_hz, h.segments
        t_before = (
            _best(partial(base.composite, u, y, fs, omega, windows, 0.8, segments=segs), 2)
            if base is not None
            else float("nan")
        )
        t_nufft = float("nan")
        if nufft is not None:
            spectra_module._direct = nufft
            try:
                fr_nufft = freqresp.identify(h, inp, out, omega=omega)
                gap = float(np.max(np.abs(fr_nufft.H - fr.H) / np.abs(fr.H)))
                assert gap < 1e-8, f"NUFFT and exact transform differ by {gap:.1e}"
                t_nufft = _best(
                    lambda h=h, i=inp, o=out, w=omega: freqresp.identify(h, i, o, omega=w)
                )
            finally:
                spectra_module._direct = exact
        t_scipy = _best(partial(_scipy, u, y, fs, windows, segs))
        rows.append((t_now, t_lpm, t_before, t_nufft, t_scipy))
        print(
            f"{rid:18s} {len(omega):4d} {t_now:7.3f} {t_lpm:7.3f} {t_before:7.3f} "
            f"{t_nufft:7.3f} {t_scipy:7.3f}"
        )
    med = np.median(np.array(rows), axis=0)
    print(
        f"{'median':18s} {'':4s} {med[0]:7.3f} {med[1]:7.3f} {med[2]:7.3f} "
        f"{med[3]:7.3f} {med[4]:7.3f}"
    )
    print(f"target: <= 0.100 s per identify; speed-up now vs before: {med[2] / med[0]:.1f}x")
    if nufft is not None:
        print(f"now / nufft: {med[0] / med[3]:.2f} (FINUFFT's advantage on the shipped campaign)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
