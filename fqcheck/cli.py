"""Command line: ``fqcheck run | validate | init | schema | criteria``.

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


def _cmd_run(args: argparse.Namespace) -> int:
    from fqcheck import pipeline

    spec_path = Path(args.spec)
    out = Path(args.out) if args.out else _default_out(spec_path)
    results = pipeline.run_to(spec_path, out)
    print(summary_line(results, out))
    return EXIT_PASS if results.verdict == "pass" else EXIT_FAIL


def summary_line(results: Results, out: Path) -> str:
    """'INCONCLUSIVE: of 24 required items 20 pass, 0 fail, 4 inconclusive (3 informational);
    report in DIR/report.pdf'."""
    outcomes = [o for _, o in results.claim_outcomes]
    n_info = len(results.checks) + len(results.comparisons) - len(outcomes)
    counts = ", ".join(f"{outcomes.count(k)} {k}" for k in ("pass", "fail", "inconclusive"))
    info = f" ({n_info} informational)" if n_info else ""
    return (f"{results.verdict.upper()}: of {len(outcomes)} required items {counts}{info}; "
            f"report in {out}/report.pdf")


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def _cmd_validate(args: argparse.Namespace) -> int:
    from fqcheck import api  # the spec stage and the registries only: no scipy, no report

    spec = api.load(Path(args.spec))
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
    from fqcheck.criteria.registry import list_criteria

    for item in list_criteria():
        print(f"{item.id:24s} {item.title}")
        for ref in item.references:
            print(f"{'':24s}   {ref}")
    return EXIT_PASS


EXIT_CODES = """\
exit codes:
  0  the campaign's claim passes (every required check and comparison, at the stated
     confidence)
  1  the run completed but the claim fails or is inconclusive (the report says which
     items and why)
  2  bad input: one line naming the file, line and key; nothing written
  3  a bug in fqcheck (one line; FQCHECK_DEBUG=1 shows the traceback)"""

HELP = {
    "run": ("run a campaign spec and write its report",
            "Identify the frequency responses, fit the LOES, evaluate the criteria and the\n"
            "comparisons, and write report.pdf, report.html and results.json into the report\n"
            "directory (replaced atomically; nothing is written when the input is bad).",
            "examples:\n"
            "  fqcheck run specs/717_column.yaml               # -> reports/717_column/\n"
            "  fqcheck run specs/717_column.yaml --out /tmp/r  # another directory\n\n"
            + EXIT_CODES),
    "validate": ("check a spec without running it",
                 "Parse and validate the spec (keys, types, units, references, data files\n"
                 "present) without reading the data; prints what it declares.",
                 "examples:\n"
                 "  fqcheck validate specs/717_column.yaml\n\n"
                 "exit codes:\n"
                 "  0  the spec is valid\n"
                 "  2  it is not: one line naming the file, line and key\n"
                 "  3  a bug in fqcheck"),
    "init": ("write a starter spec from a data file",
             "Read a record (CSV, MATLAB, HDF5, Parquet) and write a starter spec: its\n"
             "columns as channels, the time column and sample rate, the sweep segments found\n"
             "in the record, the units the header states, and comments on what to fill in.",
             "examples:\n"
             "  fqcheck init data/flight_001.csv                # -> flight_001.yaml\n"
             "  fqcheck init data/flight_001.csv --out specs/flight_001.yaml\n"
             "  fqcheck init data/flight_001.csv --out -        # print it\n\n"
             "exit codes:\n"
             "  0  the spec was written (then: fqcheck validate it)\n"
             "  2  bad input (the record cannot be read, the spec exists: --force)\n"
             "  3  a bug in fqcheck"),
    "schema": ("print the spec's JSON Schema",
               "The JSON Schema of a campaign spec, for editors (yaml-language-server:\n"
               "  # yaml-language-server: $schema=fqcheck-spec.schema.json).",
               "examples:\n"
               "  fqcheck schema > fqcheck-spec.schema.json\n\n"
               "exit codes:\n  0  printed\n  3  a bug in fqcheck"),
    "criteria": ("list the criteria and their references",
                 "Every criterion id a check may name, its title and its references.",
                 "examples:\n  fqcheck criteria\n\nexit codes:\n  0  printed\n"
                 "  3  a bug in fqcheck"),
}


def _cmd_init(args: argparse.Namespace) -> int:
    from fqcheck.spec.starter import write_starter

    target = write_starter(Path(args.record), None if args.out is None else args.out,
                           force=args.force)
    if target is not None:
        print(f"{target}: starter spec written; fill in the items marked TODO, then "
              f"`fqcheck validate {target}`")
    return EXIT_PASS


def build_parser() -> argparse.ArgumentParser:
    fmt = argparse.RawDescriptionHelpFormatter
    p = argparse.ArgumentParser(
        prog="fqcheck", formatter_class=fmt,
        description="Flying-qualities checks from piloted frequency sweeps: a YAML spec of a\n"
                    "test campaign in, a certification-support report out.",
        epilog="examples:\n"
               "  fqcheck init data/flight_001.csv      # a starter spec from a record\n"
               "  fqcheck validate specs/717_column.yaml\n"
               "  fqcheck run specs/717_column.yaml     # report in reports/717_column/\n\n"
               "'fqcheck COMMAND --help' gives each command's examples and exit codes.\n\n"
               + EXIT_CODES)
    p.add_argument("--version", action="version", version=f"fqcheck {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def command(name: str) -> argparse.ArgumentParser:
        short, desc, epilog = HELP[name]
        return sub.add_parser(name, help=short, description=desc, epilog=epilog,
                              formatter_class=fmt)

    r = command("run")
    r.add_argument("spec", help="the campaign's YAML spec")
    r.add_argument("--out", help="report directory (default reports/<spec stem>/)")
    r.set_defaults(func=_cmd_run)
    v = command("validate")
    v.add_argument("spec", help="the campaign's YAML spec")
    v.set_defaults(func=_cmd_validate)
    i = command("init")
    i.add_argument("record", help="a data file: .csv, .mat, .h5/.hdf5, .parquet")
    i.add_argument("--out", help="the spec to write (default <record stem>.yaml in the "
                   "current directory; '-' prints it)")
    i.add_argument("--force", action="store_true", help="replace an existing spec")
    i.set_defaults(func=_cmd_init)
    s = command("schema")
    s.set_defaults(func=_cmd_schema)
    c = command("criteria")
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
