"""``python killable_run.py POINT fqcheck-args...``: the real ``fqcheck`` CLI, stopped at POINT.

At POINT the process prints ``PAUSED POINT`` and sleeps, so a test can SIGKILL it there
(test code only: the product has no hooks).  Points:

* ``none``: run normally;
* ``mid_write``: half of report.pdf written into the temporary directory;
* ``before_swap``: the new report complete in the temporary directory, not yet swapped;
* ``after_swap``: swapped into place, the old report not yet deleted.
"""

from __future__ import annotations

import pathlib
import shutil
import sys
import time


def _pause(point: str) -> None:
    print(f"PAUSED {point}", flush=True)
    time.sleep(600)


def main() -> int:
    point, argv = sys.argv[1], sys.argv[2:]
    from fqcheck import cli
    from fqcheck.report import atomic

    if point == "mid_write":
        real_write = pathlib.Path.write_bytes

        def write_bytes(self: pathlib.Path, data: bytes) -> int:  # type: ignore[override]
            if self.name == "report.pdf":
                with open(self, "wb") as f:
                    f.write(data[: len(data) // 2])
                _pause(point)
            return real_write(self, data)

        pathlib.Path.write_bytes = write_bytes  # type: ignore[method-assign]
    elif point == "before_swap":
        real_exchange = atomic._exchange

        def exchange(a: pathlib.Path, b: pathlib.Path) -> bool:
            _pause(point)
            return real_exchange(a, b)

        atomic._exchange = exchange
    elif point == "after_swap":
        real_rmtree = shutil.rmtree

        def rmtree(path: object, *args: object, **kwargs: object) -> None:
            if ".tmp-" in pathlib.Path(str(path)).name:  # the old report, after the swap
                _pause(point)
            real_rmtree(path, *args, **kwargs)  # type: ignore[arg-type]

        atomic.shutil.rmtree = rmtree  # type: ignore[assignment]
    elif point != "none":
        raise SystemExit(f"unknown point {point!r}")
    return cli.main(argv)


if __name__ == "__main__":
    sys.exit(main())
