"""Progress for the stages that call a model, on stderr so ``--json`` stdout stays clean.

A whole ``tidy`` announces each stage as ``[n/m] name: what it will do`` with an estimate of
the work (items, model calls), and every progress bar inside a stage carries the same
``[n/m]`` prefix, so a person always sees which stage runs, how many remain, and (from the
bar) how long this one will take.
"""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Iterable, Iterator
from contextvars import ContextVar
from typing import TypeVar

T = TypeVar("T")

_PREFIX: ContextVar[str] = ContextVar("tidyscene_stage_prefix", default="")


def track(
    items: Iterable[T], *, total: int | None = None, desc: str = "", enabled: bool = True
) -> Iterator[T]:
    if not enabled:
        yield from items
        return
    from tqdm import tqdm

    from tidyscene.bars import bar_options

    # drawn on a terminal only; in a pipe or a log, bars are noise around the lines that
    # matter (an error, the usage line)
    yield from tqdm(items, total=total, desc=_PREFIX.get() + desc, **bar_options())


@contextlib.contextmanager
def stage_progress(n: int, m: int, name: str, estimate: str = "", *, enabled: bool = True):
    """Announce stage ``n`` of ``m`` (with ``estimate``) and prefix the bars inside it."""
    if enabled and sys.stderr.isatty():  # like the bars: a terminal's, not a log's
        print(f"[{n}/{m}] {name}" + (f": {estimate}" if estimate else ""), file=sys.stderr,
              flush=True)
    token = _PREFIX.set(f"[{n}/{m}] ")
    try:
        yield
    finally:
        _PREFIX.reset(token)
