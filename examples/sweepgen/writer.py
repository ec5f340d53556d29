"""Writing a campaign: the CSV records, truth.yaml and README.md."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from .constants import SIG_DIGITS
from .records import Campaign
from .tables import UNITS
from .truth import rounded


def write_csv(path: Path, columns: dict[str, np.ndarray], time_decimals: int) -> None:
    """CSV with a header row; time with fixed decimals, other values SIG_DIGITS significant."""
    names = list(columns)
    t = columns[names[0]]
    lines = [",".join(names)]
    rest = [columns[n] for n in names[1:]]
    tf = f"{{:.{time_decimals}f}}"
    vf = f"{{:.{SIG_DIGITS}g}}"
    for i in range(len(t)):
        lines.append(",".join([tf.format(t[i])] + [vf.format(c[i] + 0.0) for c in rest]))
    path.write_text("\n".join(lines) + "\n", encoding="ascii")


METHOD = """## How the data were made

`python examples/generate.py {name}` regenerates every file of this folder byte
for byte (fixed seed per record; numbers written with 6 significant digits,
time with fixed decimals).

- Pilot: column force made of half-cycles: a few seconds of trim, two long
  low-frequency cycles (period 17 s nominal) with small inputs (large ones would
  drive the phugoid off trim), then cycles whose nominal frequency rises 20 % per
  cycle up to 8 rad/s and 8 % per cycle above, each half-cycle with a random
  frequency error (sd 8 %), an AR(1) amplitude drift (sd 12 %), pulls 12 % larger
  than pushes, a skewed shape sin(pi tau^p) (log p sd 0.15), and occasional
  holds of 0.3-1.2 s below 3 rad/s; amplitude rises from the low-frequency to the
  mid-frequency level and further towards the top frequency; then trim. A
  first-order low-pass hand remnant (12 rad/s) is added to the true force.
- Dynamics: continuous linear models simulated at 1 kHz with
  `scipy.signal.lsim(interp=True)` (exact for inputs linear between samples);
  pure delays are whole 1 ms shifts. The feel system is driven by the true
  force, the aircraft by the true column position delayed by tau.
- Turbulence: Dryden vertical gust (MIL-F-8785C filter form, scaled to the
  stated sigma, started from its stationary distribution) entering as a gust
  angle of attack on the aerodynamic terms (X_alpha, Z_alpha, M_alpha) and the
  vane; it is not in any input channel, so it lowers coherence like real air.
- Sensors: delay, white noise, quantisation, then sampling of the 1 kHz signal
  (no anti-alias filter), plus the trim offsets.
- Truth: every parameter below is computed from the simulated state space
  itself (eigenvalues, transfer-function zeros), not copied from the design
  targets; `truth.yaml` also holds each exact transfer function (num/den in
  descending powers of s, delay_s).
"""


def write_campaign(c: Campaign, out_dir: Path) -> list[Path]:
    """Simulate and write one campaign: CSVs, truth.yaml, README.md."""
    d = out_dir / c.name
    d.mkdir(parents=True, exist_ok=True)
    recs = c.records()
    built = [c.build(r) for r in recs]
    readme = (f"# {c.title}\n\n{c.intro.strip()}\n\n{c.tables(recs, built)}\n"
              f"{METHOD.format(name=c.name)}")  # tables may add derived truth: first
    written = []
    truth: dict[str, object] = {"campaign": c.name, "title": c.title,
                                "generator": "examples/generate.py", "records": {}}
    for r, b in zip(recs, built, strict=True):
        name = r.name  # type: ignore[attr-defined]
        hz = r.sample_hz  # type: ignore[attr-defined]
        p = d / f"{name}.csv"
        write_csv(p, b.columns, time_decimals(hz))
        written.append(p)
        truth["records"][name] = {"file": f"{name}.csv",  # type: ignore[index]
                                  "columns": {k: UNITS[k] for k in b.columns}, **b.truth}
    tp = d / "truth.yaml"
    tp.write_text(yaml.safe_dump(rounded(truth, 10), sort_keys=False, width=100),
                  encoding="utf-8")
    rp = d / "README.md"
    rp.write_text(readme, encoding="utf-8")
    return [*written, tp, rp]


def time_decimals(sample_hz: int) -> int:
    return 2 if sample_hz >= 20 else 1
