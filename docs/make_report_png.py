"""Redo docs/report.png: the first pages of the 717 column report side by side.

    fqcheck run specs/717_column.yaml
    python docs/make_report_png.py [reports/717_column/report.pdf] [--pages 1-3]

Needs ``pdftoppm`` (poppler-utils) and Pillow (a matplotlib dependency).
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image

ROOT = Path(__file__).resolve().parents[1]
DPI = 70
GAP_PX = 16


def main() -> None:
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    first, last = 1, 3
    if "--pages" in sys.argv:
        spec = sys.argv[sys.argv.index("--pages") + 1]
        args = [a for a in args if a != spec]
        first, last = (int(x) for x in spec.split("-"))
    pdf = Path(args[0]) if args else ROOT / "reports" / "717_column" / "report.pdf"
    if not pdf.is_file():
        sys.exit(f"{pdf} not found: run `fqcheck run specs/717_column.yaml` first")
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(["pdftoppm", "-r", str(DPI), "-png", "-f", str(first), "-l", str(last),
                        str(pdf), f"{tmp}/page"], check=True)
        pages = [Image.open(p).convert("RGB") for p in sorted(Path(tmp).glob("page-*.png"))]
        width = sum(p.width for p in pages) + GAP_PX * (len(pages) + 1)
        height = max(p.height for p in pages) + 2 * GAP_PX
        sheet = Image.new("RGB", (width, height), (200, 200, 200))
        x = GAP_PX
        for p in pages:
            sheet.paste(p, (x, GAP_PX))
            x += p.width + GAP_PX
    out = ROOT / "docs" / "report.png"
    sheet.save(out, optimize=True)
    print(f"{out}: pages {first}-{last} of {pdf}, {sheet.width}x{sheet.height} px")


if __name__ == "__main__":
    main()
