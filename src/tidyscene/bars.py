"""The options every progress bar of the package shares (tqdm's keywords).

A bar goes to stderr (``--json`` stdout stays clean), is drawn on a terminal only
(``disable=None``: in a pipe or a log a bar is noise around the lines that matter), is cleared
when its work is done, and is as wide as the terminal.

Why a width of its own: a terminal may report no size at all -- a pseudo-terminal whose
window size was never set (``docker run -t``, ``script``, some CI runners and test harnesses)
says 0 columns and 0 lines -- and tqdm then draws nothing, so 10,000 preference examples were
embedded for minutes on a terminal without a sign of life. Such a terminal gets ``$COLUMNS``
(or 80) columns and ``$LINES`` (or 24) lines.
"""

from __future__ import annotations

import os
import sys
from typing import Any

#: the size of a terminal that reports none (and no usable ``$COLUMNS`` / ``$LINES``)
FALLBACK_COLUMNS, FALLBACK_LINES = 80, 24


def terminal_size(stream: Any = None) -> tuple[int, int]:
    """``(columns, lines)`` that ``stream`` (stderr) reports; 0 for what it does not report
    (both when it is not a terminal)."""
    stream = sys.stderr if stream is None else stream
    try:
        size = os.get_terminal_size(stream.fileno())
    except (AttributeError, OSError, ValueError):
        return 0, 0
    return size.columns, size.lines


def _env_int(name: str, default: int) -> int:
    try:
        n = int(os.environ.get(name, ""))
    except ValueError:
        return default
    return n if n > 0 else default


def bar_options(**override: Any) -> dict[str, Any]:
    """tqdm keywords for a bar on stderr (module docstring); ``override`` wins."""
    opts: dict[str, Any] = {"file": sys.stderr, "leave": False, "disable": None}
    cols, lines = terminal_size()
    if cols > 0 and lines > 0:
        opts["dynamic_ncols"] = True  # follows the terminal when it is resized
    else:
        # tqdm reads 0 columns as "no room" and 0 lines as "this bar is below the screen":
        # either way it draws nothing
        opts["ncols"] = cols if cols > 0 else _env_int("COLUMNS", FALLBACK_COLUMNS)
        opts["nrows"] = lines if lines > 0 else _env_int("LINES", FALLBACK_LINES)
    opts.update(override)
    return opts
