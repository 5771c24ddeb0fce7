"""One BLAS thread for the stages of a tidy whose matrices are small.

A house's areas and its placements multiply and decompose many small matrices (a room's
60 x 60 Laplacian and its k-means distances, a request's few hundred scores). OpenBLAS hands
each call to its threads, and the threads spin waiting for the next one: on a machine with a
busy core that spinning took more CPU than the arithmetic (the 10,000-object house's areas:
4.4-6.7 s of CPU on the default two threads under load, 1.2-1.4 s on one).

A product's last bits can depend on how OpenBLAS splits it between threads, so only stages
whose results were checked to be the same either way are wrapped (``scripts/same_plans.py``;
the areas of every bundled Housekeep episode): detection is not (one of its scores moved in
the 15th digit).
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import ParamSpec, TypeVar

P = ParamSpec("P")
R = TypeVar("R")


def one_blas_thread(fn: Callable[P, R]) -> Callable[P, R]:
    """``fn`` run with BLAS limited to one thread (threadpoolctl; restored after)."""

    @functools.wraps(fn)
    def run(*args: P.args, **kwargs: P.kwargs) -> R:
        from threadpoolctl import threadpool_limits

        with threadpool_limits(limits=1, user_api="blas"):
            return fn(*args, **kwargs)

    return run
