"""Command line: ``fqcheck run | validate | schema | criteria``.

Exit codes (architecture.md): 0 the campaign's claim is shown (every required check
and comparison passes at the stated confidence); 1 the run completed but the claim
failed or is inconclusive (the report is written and says which items and why); 2 bad
input (one message naming file, line and key; nothing written); 3 a bug in fqcheck.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from fqcheck import __version__
from fqcheck.errors import FqcheckError

if TYPE_CHECKING:
    from fqcheck.report.results import Results

EXIT_PASS, EXIT_FAIL, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3


def _default_out(spec_path: Path) -> Path:
    return Path("reports") / spec_path.stem


FORMATS = ("pdf", "html", "json")


def _formats(text: str) -> tuple[str, ...]:
    """``--format pdf,html,json``: the files to write (any order, each once)."""
    chosen = tuple(dict.fromkeys(f.strip().lower() for f in text.split(",") if f.strip()))
    bad = [f for f in chosen if f not in FORMATS]
    if bad or not chosen:
        raise FqcheckError(f"--format {text!r}: choose from {', '.join(FORMATS)}, "
                           "comma-separated (e.g. --format json)", key="format")
    return chosen


def _cmd_run(args: argparse.Namespace) -> int:
    from fqcheck.progress import ProgressDisplay

    formats = _formats(args.format)
    with ProgressDisplay(quiet=args.quiet) as progress:
        from fqcheck import pipeline

        spec_path = Path(args.spec)
        out = Path(args.out) if args.out else _default_out(spec_path)
        results = pipeline.run_to(spec_path, out, formats=formats, progress=progress)
    print(summary_line(results, out, formats))
    return EXIT_PASS if results.verdict == "pass" else EXIT_FAIL


def summary_line(results: Results, out: Path, formats: Sequence[str] = FORMATS) -> str:
    """'INCONCLUSIVE: of 24 required items 20 pass, 0 fail, 4 inconclusive (3 informational);
    report in DIR/report.pdf' (or the first file written: report.html, results.json)."""
    outcomes = [o for _, o in results.claim_outcomes]
    n_info = len(results.checks) + len(results.comparisons) - len(outcomes)
    n_advisory = sum(v.advisory for v in results.checks)
    counts = ", ".join(f"{outcomes.count(k)} {k}" for k in ("pass", "fail", "inconclusive"))
    info = ""
    if n_info:
        info = f" ({n_info} informational" + (f", {n_advisory} of them advisory" if n_advisory
                                             else "") + ")"
    first = next(name for fmt, name in (("pdf", "report.pdf"), ("html", "report.html"),
                                        ("json", "results.json")) if fmt in formats)
    return (f"{results.verdict.upper()}: of {len(outcomes)} required items {counts}{info}; "
            f"{'report' if first != 'results.json' else 'results'} in {out}/{first}")


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def _cmd_validate(args: argparse.Namespace) -> int:
    from fqcheck import pipeline

    spec = pipeline.load(Path(args.spec))
    counts = [_count(len(spec.datasets), "dataset"), _count(len(spec.responses), "response"),
              _count(len(spec.fits), "fit"), _count(len(spec.checks), "check"),
              _count(len(spec.comparisons), "comparison")]
    if spec.timing_checks:
        counts.append(_count(len(spec.timing_checks), "timing check"))
    print(f"{args.spec}: valid ({', '.join(counts)})")
    return EXIT_PASS


def _cmd_schema(args: argparse.Namespace) -> int:
    from fqcheck.spec import json_schema

    print(json.dumps(json_schema(), indent=2, sort_keys=False))
    return EXIT_PASS


def _cmd_criteria(args: argparse.Namespace) -> int:
    """Every criterion, then each boundary it reads under ``--standard``: value, confidence
    tag, document (edition) paragraph / table / figure and the confirming sources, with
    the named alternatives of disputed numbers."""
    from fqcheck.criteria.boundaries import default_boundaries, edition_sets, secondary_sources
    from fqcheck.criteria.registry import criterion_boundaries, list_criteria
    from fqcheck.report.summary import boundary_value_full

    bset = default_boundaries(args.standard)
    print(f"Criteria and boundaries under {args.standard} (sets: "
          f"{', '.join(edition_sets(args.standard))}; the later set wins a key)")
    items = [i for i in list_criteria() if args.criterion in (None, i.id)]
    if not items:
        known = ", ".join(i.id for i in list_criteria())
        raise FqcheckError(f"unknown criterion {args.criterion!r} (known: {known})")
    for item in items:
        print(f"\n{item.id} - {item.title}")
        for ref in item.references:
            print(f"  reference: {ref}")
        for b in criterion_boundaries(item.id, bset):
            flag = "  [UNVERIFIED: advisory]" if b.unverified else ""
            print(f"  {b.name} = {boundary_value_full(b)}  [{b.confidence}]{flag}")
            print(f"      {b.source}  (set {b.set})")
            if b.note:
                print(f"      note: {b.note}")
            for a in b.alternatives:
                print(f"      alternative {a.variant!r} = {boundary_value_full(a)} "
                      f"[{a.confidence}]: {a.source}")
    if args.sources:
        print("\nSecondary sources (confirmed by):")
        for sid, info in secondary_sources().items():
            print(f"  {sid}: {info['what']}\n      where: {info['where']}")
    return EXIT_PASS


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fqcheck", description=__doc__.splitlines()[0])
    p.add_argument("--version", action="version", version=f"fqcheck {__version__}")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a campaign spec and write its report")
    r.add_argument("spec", help="the campaign's YAML spec")
    r.add_argument("--out", help="report directory (default reports/<spec stem>/)")
    r.add_argument("--format", default="pdf,html,json",
                   help="files to write, comma-separated: pdf, html, json (default all three; "
                        "json alone gives the numbers without drawing a figure)")
    r.add_argument("--quiet", "-q", action="store_true",
                   help="no progress display (it is shown only on a terminal, after 1 s)")
    r.set_defaults(func=_cmd_run)
    v = sub.add_parser("validate", help="check a spec without running it")
    v.add_argument("spec")
    v.set_defaults(func=_cmd_validate)
    s = sub.add_parser("schema", help="print the spec's JSON Schema")
    s.set_defaults(func=_cmd_schema)
    c = sub.add_parser("criteria", help="list the criteria and every boundary with its "
                                        "document, edition and paragraph/table/figure")
    c.add_argument("--standard", choices=("MIL-STD-1797A", "MIL-F-8785C"),
                   default="MIL-STD-1797A", help="edition whose boundaries are listed")
    c.add_argument("--criterion", help="list one criterion only")
    c.add_argument("--sources", action="store_true",
                   help="also list the secondary sources the boundaries cite")
    c.set_defaults(func=_cmd_criteria)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except FqcheckError as exc:
        print(f"fqcheck: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("fqcheck: interrupted; nothing written", file=sys.stderr)
        return 130
    except Exception as exc:  # a bug, not bad input: say so in one line
        if os.environ.get("FQCHECK_DEBUG"):
            raise
        print(f"fqcheck: internal error (please report; set FQCHECK_DEBUG=1 for the traceback): "
              f"{type(exc).__name__}: {exc}", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
