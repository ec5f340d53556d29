"""A small valid campaign written into tmp_path, and a helper that mutates it."""

from __future__ import annotations

from pathlib import Path

VALID = """\
fqcheck: 1
title: Test campaign
data_date: 2024-03-01
datasets:
  orig:
    file: ../data/orig.csv
    sample_rate_hz: 50
    channels:
      F: {column: force, units: lb}
      d: {column: pos, units: in}
      q: {column: q, units: deg/s, delay: 0.02}
    segments: [[0, 1], [1.5, 1.9]]
    condition: {config: cruise, altitude_ft: 31000}
  design:
    model: {num: [1], den: [1, 2, 1], delay: 0.1}
  ss:
    model: {A: [[-1]], B: [[1]], C: [[2]], D: [[0]]}
  sim:
    simulate: {model: {num: [1], den: [1, 1]}, input: {dataset: orig, channel: F}, output: y}
responses:
  r1: {dataset: orig, input: F, output: d}
  r2: {dataset: design, omega: {min: 0.1}}
  r3: {dataset: sim, input: F, output: y}
phugoid:
  ph: {dataset: orig, channel: q, release: 0.5}
fits:
  f1:
    response: r1
    form: second_order
    range: [0.3, 30]
    fixed: {omega: phugoid.ph.omega, tau: 0}
    cost: {K: 0.0175}
  f2:
    responses: [r1, r3]
    form: [second_order, second_order]
    range: [0.1, 10]
    fixed: {zeta: fits.f1.zeta}
checks:
  - {criterion: muad, fit: f1}
  - {criterion: cap, response: r2}
comparisons:
  - {kind: redesign_transparency, baseline: f1, candidate: f2, spread: [f1]}
"""


def write_campaign(tmp_path: Path, text: str = VALID, rows: int = 100) -> Path:
    """campaign/specs/s.yaml and campaign/data/orig.csv (50 Hz, columns time,force,pos,q)."""
    root = tmp_path / "campaign"
    (root / "specs").mkdir(parents=True, exist_ok=True)
    (root / "data").mkdir(exist_ok=True)
    lines = ["time,force,pos,q"] + [f"{k / 50:.4f},{k},{2 * k},{3 * k}" for k in range(rows)]
    (root / "data" / "orig.csv").write_text("\n".join(lines) + "\n")
    spec = root / "specs" / "s.yaml"
    spec.write_text(text)
    return spec


def mutate(old: str, new: str, text: str = VALID) -> str:
    assert old in text, old
    return text.replace(old, new, 1)


def line_with(text: str, fragment: str) -> int:
    """1-based line of the first line containing ``fragment`` (the independent truth)."""
    return next(i for i, ln in enumerate(text.splitlines(), 1) if fragment in ln)
