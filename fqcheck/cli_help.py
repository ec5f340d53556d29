"""The help texts of ``fqcheck``'s commands (``cli.build_parser``): a summary, a
description and the epilog with examples and exit codes, per command."""

from __future__ import annotations

EXIT_CODES = """\
exit codes:
  0  the campaign's claim passes (every required check and comparison, at the stated
     confidence)
  1  the run completed but the claim fails or is inconclusive (the report says which
     items and why)
  2  bad input: one line naming the file, line and key; nothing written
  3  a bug in fqcheck (one line; FQCHECK_DEBUG=1 shows the traceback)"""

HELP = {
    "run": ("run campaign specs and write their reports",
            "Identify the frequency responses, fit the LOES, evaluate the criteria and the\n"
            "comparisons, and write report.pdf, report.html and results.json into the report\n"
            "directory (replaced atomically; nothing is written when the input is bad).\n"
            "Several specs, or a directory, run as a programme with an index of verdicts.",
            "examples:\n"
            "  fqcheck run specs/717_column.yaml               # -> reports/717_column/\n"
            "  fqcheck run specs/717_column.yaml --out /tmp/r  # another directory\n"
            "  fqcheck run specs/ --jobs 2                     # a programme, reports/index.html\n"
            "  fqcheck run specs/717_column.yaml --no-cache    # recompute every stage\n\n"
            + EXIT_CODES + "\n  (a programme exits with the worst code of its campaigns)"),
    "validate": ("check a spec (--full: run it, writing nothing)",
                 "Parse and validate the spec (keys, types, units, references, data files\n"
                 "present, every check's criterion options and boundaries) without reading\n"
                 "the data; prints what it declares. With --full,\n"
                 "also read the data and run every stage without writing a report: whatever\n"
                 "run would refuse (a window longer than the record, a fit range with no\n"
                 "coherent point), validate --full refuses.",
                 "examples:\n"
                 "  fqcheck validate specs/717_column.yaml         # the spec, in under a second\n"
                 "  fqcheck validate --full specs/717_column.yaml  # and the data, every stage\n\n"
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
    "criteria": ("list the criteria and every boundary with its document, edition and "
                 "paragraph/table/figure",
                 "Every criterion id a check may name, its title and references, and each\n"
                 "boundary it reads under --standard with its value, confidence and source.",
                 "examples:\n  fqcheck criteria\n  fqcheck criteria --standard MIL-F-8785C "
                 "--criterion cap --sources\n\nexit codes:\n  0  printed\n"
                 "  2  an unknown criterion\n  3  a bug in fqcheck"),
}
