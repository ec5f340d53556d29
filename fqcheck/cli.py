"""Command line: ``fqcheck run | validate | init | schema | criteria``.

Exit codes (architecture.md): 0 the campaign's claim is shown (every required check
and comparison passes at the stated confidence); 1 the run completed but the claim
failed or is inconclusive (the report is written and says which items and why); 2 bad
input (one message naming file, line and key; nothing written); 3 a bug in fqcheck; 130
interrupted (Ctrl-C: one line saying what is on disk).

What reaches the terminal is one line per message: control characters from the spec
or the arguments are shown escaped, a library's warning is one ``fqcheck: warning:``
line (the pipeline turns its own warnings into findings of the report), and no
traceback is ever printed unless ``FQCHECK_DEBUG=1``."""

from __future__ import annotations

import os
import signal
import sys


def _interrupted_at_start_up(signum: int, frame: object) -> None:
    os.write(2, b"fqcheck: interrupted; nothing written\n")
    os._exit(130)


# Ctrl-C while the command line loads (before main() installs its handler): nothing is
# written yet, so end at once, quietly. Only for the command itself, not an importer.
if __name__ == "__main__" or os.path.basename(sys.argv[0] if sys.argv else "") == "fqcheck":
    signal.signal(signal.SIGINT, _interrupted_at_start_up)

import argparse  # noqa: E402
import json  # noqa: E402
import threading  # noqa: E402
from collections.abc import Iterator, Sequence  # noqa: E402
from contextlib import contextmanager  # noqa: E402
from pathlib import Path  # noqa: E402
from types import FrameType  # noqa: E402
from typing import TYPE_CHECKING, NoReturn  # noqa: E402

from fqcheck import __version__  # noqa: E402
from fqcheck.cli_help import EXIT_CODES, HELP  # noqa: E402
from fqcheck.errors import FqcheckError, ReportError  # noqa: E402
from fqcheck.terminal import Messages as _Messages  # noqa: E402
from fqcheck.terminal import say as _say  # noqa: E402

if TYPE_CHECKING:
    from fqcheck.report.results import Results

EXIT_PASS, EXIT_FAIL, EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED = 0, 1, 2, 3, 130


class _Interrupts:
    """SIGINT raises KeyboardInterrupt and is remembered: an exception that follows an
    interrupt (an import it broke, say) is the interrupt, not a bug."""

    def __init__(self) -> None:
        self.seen = False

    def handler(self, signum: int, frame: FrameType | None) -> None:
        self.seen = True
        raise KeyboardInterrupt

    @contextmanager
    def installed(self) -> Iterator[None]:
        self.seen = False
        if threading.current_thread() is not threading.main_thread():
            yield
            return
        previous = signal.signal(signal.SIGINT, self.handler)
        try:
            yield
        finally:
            # the command is done: a Ctrl-C while the interpreter exits changes nothing
            signal.signal(signal.SIGINT, signal.SIG_IGN if previous is _interrupted_at_start_up
                          else previous)


_interrupts = _Interrupts()


def _check_environment() -> None:
    """Refuse malformed environment variables before anything reads them (numpy reads
    SOURCE_DATE_EPOCH at import); an empty SOURCE_DATE_EPOCH is the same as none."""
    if "SOURCE_DATE_EPOCH" in os.environ and not os.environ["SOURCE_DATE_EPOCH"].strip():
        del os.environ["SOURCE_DATE_EPOCH"]
    from fqcheck.report import environment

    environment.check()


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


class _RunState:
    """What is on disk if a run stops now (for the interrupt message)."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self.out: Path | None = None
        self.previous = False
        self.programme = False

    def interrupted(self) -> str:
        if self.programme:  # each campaign's report is swapped in whole, or not at all
            return "interrupted; every report is either the previous one or a complete new one"
        if self.out is not None:
            from fqcheck.report import atomic

            try:
                target = self.out.resolve()
            except (OSError, RuntimeError):
                target = self.out
            if target in atomic.committed:
                return "interrupted; the new report is complete"
            if self.previous:
                return "interrupted; the previous report is intact"
        return "interrupted; nothing written"


_state = _RunState()


def _spec_paths(given: Sequence[str]) -> tuple[list[Path], bool]:
    """The spec files named (a directory: its *.yaml and *.yml, sorted), and whether this is
    a programme (several specs, or a directory)."""
    paths: list[Path] = []
    programme = len(given) > 1
    for g in given:
        p = Path(g)
        try:
            is_dir = p.is_dir()
        except OSError:  # a name too long ...: the loader says so
            is_dir = False
        if is_dir and p.suffix.lower() in (".yaml", ".yml"):
            raise FqcheckError("is a directory, not a spec file", file=p, key="SPEC")
        if is_dir:
            programme = True
            found = sorted([*p.glob("*.yaml"), *p.glob("*.yml")])
            if not found:
                raise FqcheckError("the directory holds no *.yaml spec", file=p, key="SPEC")
            paths.extend(found)
        else:
            paths.append(p)
    return paths, programme


def _cache_dir(args: argparse.Namespace) -> Path | None:
    if args.no_cache:
        return None
    from fqcheck.pipeline.cache import default_directory

    return Path(args.cache) if args.cache else default_directory()


def _cmd_run(args: argparse.Namespace) -> int:
    if args.out is not None and not args.out.strip():
        raise ReportError("is empty", key="--out", hint="give the report directory")
    formats = _formats(args.format)
    specs, programme = _spec_paths(args.spec)
    if programme or args.scheduler:
        if set(formats) != set(FORMATS):
            raise FqcheckError(f"--format {args.format!r} is for one campaign; a programme "
                               "writes every report in full (its index links them)",
                               key="format")
        return _run_programme(args, specs)
    spec_path = specs[0]
    out = Path(args.out) if args.out is not None else _default_out(spec_path)
    from fqcheck.progress import ProgressDisplay
    from fqcheck.report import atomic

    _state.out = out
    _state.previous = atomic.holds_report(out)
    with ProgressDisplay(quiet=args.quiet) as progress:
        from fqcheck import pipeline

        cache = pipeline.StageCache(_cache_dir(args))
        results = pipeline.run_to(spec_path, out, cache, formats=formats, progress=progress)
    _say(summary_line(results, out, formats))
    return EXIT_PASS if results.verdict == "pass" else EXIT_FAIL


def _run_programme(args: argparse.Namespace, specs: list[Path]) -> int:
    """Every spec into ``<out>/<spec stem>/`` (default reports/), the index beside them."""
    from fqcheck.programme import programme_exit_code, run_programme, write_index

    root = Path(args.out) if args.out else Path("reports")
    _state.programme = True
    stems: dict[str, Path] = {}
    for p in specs:
        if p.stem in stems and stems[p.stem].resolve() != p.resolve():
            raise FqcheckError(f"two specs would write the same report directory "
                               f"{root / p.stem}: {stems[p.stem]} and {p}", key="SPEC",
                               hint="rename one, or run them with different --out")
        stems[p.stem] = p
    tasks = [(str(p), str(root / stem)) for stem, p in stems.items()]
    jobs = args.jobs if args.jobs is not None else _usable_cpus()
    outcomes = run_programme(tasks, jobs=jobs, cache_dir=_cache_dir(args),
                             scheduler=args.scheduler)
    for o in outcomes:
        if o.verdict is None:
            _say(f"{o.spec}: {'BAD INPUT' if o.exit_code == EXIT_BAD_INPUT else 'ERROR'}: "
                 f"{o.error}", sys.stderr)
        else:
            note = " (up to date)" if o.up_to_date else ""
            _say(f"{o.spec}: {o.verdict.upper()}{note}; report in {o.out}/report.pdf")
    _, html = write_index(outcomes, root)
    code = programme_exit_code(outcomes)
    verdicts = [o.verdict for o in outcomes]
    counts = ", ".join(f"{verdicts.count(k)} {k}" for k in ("pass", "fail", "inconclusive"))
    bad = verdicts.count(None)
    _say(f"PROGRAMME: {len(outcomes)} campaigns: {counts}"
         + (f", {bad} not run (bad input or error)" if bad else "") + f"; index in {html}")
    return code


def _usable_cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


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
    from fqcheck import api  # the spec stage and the registries only: no scipy, no report

    spec = api.load(Path(args.spec))
    if args.full:
        from fqcheck import pipeline

        pipeline.run(spec)  # every stage, nothing written: refuses what run refuses
    counts = [_count(len(spec.datasets), "dataset"), _count(len(spec.responses), "response"),
              _count(len(spec.fits), "fit"), _count(len(spec.checks), "check"),
              _count(len(spec.comparisons), "comparison")]
    if spec.timing_checks:
        counts.append(_count(len(spec.timing_checks), "timing check"))
    if args.full:
        _say(f"{args.spec}: valid ({', '.join(counts)}); every stage ran on the data")
    else:
        _say(f"{args.spec}: valid as a spec ({', '.join(counts)}); the data were not read "
             "(--full runs every stage on them)")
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


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line (and exit 2) like any other bad input."""

    def error(self, message: str) -> NoReturn:
        _say(f"fqcheck: error: {self.prog}: {message} (hint: {self.prog} --help)", sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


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
    p = _Parser(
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
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND",
                           parser_class=_Parser)

    def command(name: str) -> argparse.ArgumentParser:
        short, desc, epilog = HELP[name]
        return sub.add_parser(name, help=short, description=desc, epilog=epilog,
                              formatter_class=fmt)

    r = command("run")
    r.add_argument("spec", nargs="+", metavar="SPEC",
                   help="a campaign's YAML spec; several, or a directory of them, run as a "
                        "programme (one report directory each and an index)")
    r.add_argument("--out", help="report directory (default reports/<spec stem>/), replaced "
                                 "only if empty or an earlier fqcheck report; for a "
                                 "programme the parent of the report directories (default "
                                 "reports/)")
    r.add_argument("--format", default="pdf,html,json",
                   help="files to write, comma-separated: pdf, html, json (default all three; "
                        "json alone gives the numbers without drawing a figure)")
    r.add_argument("--quiet", "-q", action="store_true",
                   help="no progress display (it is shown only on a terminal, after 1 s)")
    r.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="campaigns run at once on a local process pool (default: the usable "
                        "CPUs)")
    cache = r.add_mutually_exclusive_group()
    cache.add_argument("--cache", metavar="DIR",
                       help="the stage cache (default $FQCHECK_CACHE_DIR, else "
                            "$XDG_CACHE_HOME/fqcheck, else ~/.cache/fqcheck)")
    cache.add_argument("--no-cache", action="store_true",
                       help="compute every response and fit, read and write no cache")
    r.add_argument("--scheduler", metavar="ADDRESS",
                   help="run the campaigns on the Dask cluster at ADDRESS (tcp://host:port; "
                        "pip install 'fqcheck[dask]')")
    r.set_defaults(func=_cmd_run)
    v = command("validate")
    v.add_argument("spec", help="the campaign's YAML spec")
    v.add_argument("--full", action="store_true",
                   help="also read the data and run every stage, writing nothing: "
                        "refuses whatever run would refuse (takes as long as a run)")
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
    c.add_argument("--standard", choices=("MIL-STD-1797A", "MIL-F-8785C"),
                   default="MIL-STD-1797A", help="edition whose boundaries are listed")
    c.add_argument("--criterion", help="list one criterion only")
    c.add_argument("--sources", action="store_true",
                   help="also list the secondary sources the boundaries cite")
    c.set_defaults(func=_cmd_criteria)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    _state.reset()
    messages = _Messages()
    with _interrupts.installed(), messages.installed():
        try:
            args = build_parser().parse_args(argv)
            _check_environment()
            rc = int(args.func(args))
            if _interrupts.seen:  # a library swallowed the KeyboardInterrupt (a fork hook ...)
                return _interrupted()
            return rc
        except SystemExit as exc:  # argparse: --help, --version, a usage error
            return int(exc.code) if isinstance(exc.code, int) else EXIT_BAD_INPUT
        except FqcheckError as exc:
            if _interrupts.seen:
                return _interrupted()
            _say(f"fqcheck: error: {exc}", sys.stderr)
            return EXIT_BAD_INPUT
        except KeyboardInterrupt:
            return _interrupted()
        except BaseException as exc:  # a bug, not bad input: say so in one line
            if _interrupts.seen:  # e.g. an ImportError from an import Ctrl-C broke
                return _interrupted()
            if os.environ.get("FQCHECK_DEBUG"):
                raise
            if not isinstance(exc, Exception):
                raise
            _say("fqcheck: internal error (please report; set FQCHECK_DEBUG=1 for the "
                 f"traceback): {type(exc).__name__}: {exc}", sys.stderr)
            return EXIT_INTERNAL


def _interrupted() -> int:
    main_thread = threading.current_thread() is threading.main_thread()
    if main_thread:  # a second Ctrl-C must not cut the line short
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        _say(f"fqcheck: {_state.interrupted()}", sys.stderr)
    finally:
        if main_thread:
            signal.signal(signal.SIGINT, _interrupts.handler)
    return EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
