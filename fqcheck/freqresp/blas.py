"""BLAS on one thread, for results that do not depend on the machine's cores.

A threaded BLAS/LAPACK call splits its sums across threads, so the last bits of a product
depend on the thread count; an optimizer can then cross a termination test differently
(a two-thread process pool worker and a one-thread Dask worker gave different fits). The
products here are small: one thread loses nothing, and a threaded gemm of these shapes
stalls for tens of ms on a loaded 2-core machine.
"""

from __future__ import annotations

from contextlib import AbstractContextManager

from threadpoolctl import ThreadpoolController

_controller: ThreadpoolController | None = None


def one_blas_thread() -> AbstractContextManager[object]:
    """Context limiting BLAS to one thread (``threadpoolctl``; the controller is built once)."""
    global _controller
    if _controller is None:
        _controller = ThreadpoolController()
    limiter: AbstractContextManager[object] = _controller.limit(limits=1, user_api="blas")
    return limiter
