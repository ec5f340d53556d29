"""``python killable_run.py POINT fqcheck-args...``: the real ``fqcheck`` CLI, stopped at POINT.

At POINT the process prints ``PAUSED POINT`` and sleeps, so a test can SIGKILL it (or
press Ctrl-C: SIGINT to the process group) there (test code only: the product has no
hooks). Points:

* ``none``: run normally;
* ``fit``: at the first LOES fit;
* ``figure``: in a figure worker process, at its first figure (the report process is
  laying out the PDF meanwhile);
* ``mid_write``: half of report.pdf written into the temporary directory;
* ``before_swap``: the new report complete in the temporary directory, not yet swapped;
* ``during_swap``: inside the swap, where SIGINT is held back: pauses 3 s only, then the
  swap goes on;
* ``after_swap``: swapped into place, the old report not yet deleted.

Faults without a pause:

* ``import``: SIGINT arrives while ``scipy.optimize`` is being imported;
* ``import_error``: the same, and the importing library turns the KeyboardInterrupt into an
  ImportError (as C extensions can);
* ``kill_worker``: a figure worker SIGKILLs itself at its first figure (prints
  ``worker killed`` first).
"""

from __future__ import annotations

import importlib.abc
import os
import pathlib
import shutil
import signal
import sys
import time
from typing import Any


def _pause(point: str, seconds: float = 600) -> None:
    print(f"PAUSED {point}", flush=True)
    time.sleep(seconds)


class _InterruptedImport(importlib.abc.MetaPathFinder):
    """Ctrl-C (SIGINT to this process) in the middle of importing ``name``."""

    def __init__(self, name: str, as_import_error: bool) -> None:
        self.name, self.as_import_error, self.done = name, as_import_error, False

    def find_spec(self, fullname: str, path: Any, target: Any = None) -> None:
        if fullname != self.name or self.done:
            return None
        self.done = True
        try:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(5)  # the handler raises KeyboardInterrupt in here
        except KeyboardInterrupt:
            if self.as_import_error:
                raise ImportError(f"{fullname} failed to import (interrupted)") from None
            raise
        return None


def main() -> int:
    point, argv = sys.argv[1], sys.argv[2:]
    from fqcheck import cli
    from fqcheck.report import atomic

    parent = os.getpid()
    if point in ("import", "import_error"):
        sys.meta_path.insert(0, _InterruptedImport("scipy.optimize", point == "import_error"))
    elif point == "fit":
        from fqcheck import loes

        real_fit = loes.fit

        def fit(*args: Any, **kwargs: Any) -> Any:
            _pause(point)
            return real_fit(*args, **kwargs)

        loes.fit = fit
    elif point in ("figure", "kill_worker"):
        from fqcheck.report import plots

        real_to_svg = plots.to_svg

        def to_svg(*args: Any, **kwargs: Any) -> str:
            if os.getpid() != parent:  # a worker process
                if point == "figure":
                    _pause(point)
                print("worker killed", flush=True)
                os.kill(os.getpid(), signal.SIGKILL)
            return real_to_svg(*args, **kwargs)

        plots.to_svg = to_svg
    elif point == "mid_write":
        real_write = pathlib.Path.write_bytes

        def write_bytes(self: pathlib.Path, data: bytes) -> int:  # type: ignore[override]
            if self.name == "report.pdf":
                with open(self, "wb") as f:
                    f.write(data[: len(data) // 2])
                _pause(point)
            return real_write(self, data)

        pathlib.Path.write_bytes = write_bytes  # type: ignore[method-assign]
    elif point == "before_swap":
        real_held = atomic._sigint_held

        def held() -> Any:
            _pause(point)
            return real_held()

        atomic._sigint_held = held
    elif point == "during_swap":
        real_exchange = atomic._exchange

        def exchange(a: pathlib.Path, b: pathlib.Path) -> bool:
            _pause(point, 3.0)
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
