#!/usr/bin/env python3
"""Simulator of piloted frequency sweeps: the example campaigns and their truth.

    python examples/generate.py [campaign ...] [--out DIR]

writes, for each campaign, ``DIR/<campaign>/*.csv`` (the flight-test records),
``truth.yaml`` (the generating truth, machine-readable) and ``README.md`` (the
same truth as tables). ``DIR`` defaults to this folder; with no campaign named,
all are written. The records are reproducible byte for byte (fixed seed per
record, fixed number formats); the truth to 8 significant figures across the
supported numpy/scipy releases, and byte for byte with ``constraints.txt``
(docs/examples.md).

The simulator itself is the package ``examples/sweepgen/`` (method in its
docstring, layout in ``docs/examples.md``); this file is its command line.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

HERE = Path(__file__).resolve().parent
for _p in (HERE.parent, HERE):  # run as a script from a checkout: fqcheck and sweepgen
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

from sweepgen.campaigns import campaigns  # noqa: E402
from sweepgen.writer import write_campaign  # noqa: E402


def main(argv: Sequence[str] | None = None) -> int:
    all_c = campaigns()
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    p.add_argument("campaign", nargs="*", help=f"any of {', '.join(all_c)} (default: all)")
    p.add_argument("--out", type=Path, default=HERE, help="output folder (default: examples/)")
    a = p.parse_args(argv)
    names = a.campaign or list(all_c)
    for n in names:
        if n not in all_c:
            p.error(f"unknown campaign {n!r}; choose from {', '.join(all_c)}")
    for n in names:
        for f in write_campaign(all_c[n], a.out):
            print(f"wrote {f} ({f.stat().st_size / 1e6:.2f} MB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
