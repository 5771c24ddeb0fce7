"""Options and output helpers shared by the command modules."""

from __future__ import annotations

import json
import re
import sys
from typing import Any

import typer
from rich.console import Console, ConsoleDimensions

#: Tables are laid out at least this wide: in a narrower terminal (``COLUMNS=10``) rich
#: would squeeze every cell to an ellipsis or nothing; lines that wrap can still be read.
MIN_WIDTH = 80


class _Console(Console):
    @property  # type: ignore[override]
    def size(self) -> ConsoleDimensions:
        got = Console.size.fget(self)  # type: ignore[attr-defined]
        return ConsoleDimensions(max(got.width, MIN_WIDTH), got.height)

    @size.setter
    def size(self, value: tuple[int, int]) -> None:
        Console.size.fset(self, value)  # type: ignore[attr-defined]

    def on_broken_pipe(self) -> None:
        """``tidyscene ... | head``: the reader left. rich would exit 1; that is no failure."""
        import contextlib
        import os

        self.quiet = True
        with contextlib.suppress(OSError, ValueError):
            stream = sys.stderr if self.stderr else sys.stdout
            os.dup2(os.open(os.devnull, os.O_WRONLY), stream.fileno())
        raise SystemExit(0)


#: Tables and progress go to stderr-free stdout; errors and notes to stderr.
console = _Console(highlight=False)
err_console = _Console(stderr=True, highlight=False)

JsonOpt = typer.Option(False, "--json", help="Print a machine-readable JSON result.")


def counts(text: str, flag: str) -> tuple[int, ...]:
    """``0,1,3,5`` (or one number) as numbers >= 0, for options such as ``--k`` and ``--ask``
    that run once per number; anything else is one line naming the flag."""
    from tidyscene.errors import InputError

    try:
        got = tuple(int(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise InputError(f"{flag} {text!r}: expected numbers separated by commas") from None
    if not got or any(x < 0 for x in got):
        raise InputError(f"{flag} {text!r}: expected numbers >= 0 separated by commas")
    return got


def print_json(data: Any) -> None:
    """Print JSON to stdout, nothing else, so ``--json`` output pipes into other tools.

    Non-ASCII text is written as itself on a UTF-8 stdout and as JSON ``\\u`` escapes on any
    other (``PYTHONIOENCODING=ascii``), so the output is valid JSON either way."""
    enc = (getattr(sys.stdout, "encoding", None) or "utf-8").lower().replace("_", "-")
    sys.stdout.write(json.dumps(data, indent=2, ensure_ascii=enc not in ("utf-8", "utf8"),
                                allow_nan=False) + "\n")
    sys.stdout.flush()


# ---------------------------------------------------------------------------- safe text
# Ids, categories, file names and model replies are data: they may hold rich markup ("[/]"),
# ANSI escapes or newlines. Everything printed from data goes through these two helpers.
_ANSI = re.compile(r"\x1b(?:\[[0-?]*[ -/]*[@-~]|\][^\x07\x1b]*(?:\x07|\x1b\\)?|[@-Z\\-_])")
_BIDI = {0x202A, 0x202B, 0x202C, 0x202D, 0x202E, 0x2066, 0x2067, 0x2068, 0x2069}


def _escape_char(ch: str) -> str:
    return {"\n": "\\n", "\r": "\\r", "\t": "\\t"}.get(ch, f"\\x{ord(ch):02x}" if ord(ch) < 256
                                                       else f"\\u{ord(ch):04x}")


def _is_control(ch: str) -> bool:
    o = ord(ch)
    return o < 32 or 0x7F <= o < 0xA0 or o in _BIDI or o in (0x2028, 0x2029)


def one_line(text: str) -> str:
    """``text`` with ANSI sequences removed and control characters written as escapes."""
    text = _ANSI.sub("", str(text))
    return "".join(_escape_char(c) if _is_control(c) else c for c in text)


def safe(text: object) -> str:
    """Data for a rich console string: one line, no terminal escapes, markup escaped."""
    from rich.markup import escape

    return escape(one_line(str(text)))


# ---------------------------------------------------------------------------- number options
def check_finite(
    flag: str, value: float, *, low: float | None = None, high: float | None = None
) -> float:
    """A numeric option is a finite number within [low, high]; else one InputError line."""
    import math

    from tidyscene.errors import InputError

    if not math.isfinite(value):
        raise InputError(f"{flag} must be a finite number (got {value})")
    if low is not None and value < low:
        raise InputError(f"{flag} must be >= {low:g} (got {value:g})")
    if high is not None and value > high:
        raise InputError(f"{flag} must be <= {high:g} (got {value:g})")
    return value


def check_positive(flag: str, value: float) -> float:
    from tidyscene.errors import InputError

    check_finite(flag, value)
    if value <= 0:
        raise InputError(f"{flag} must be > 0 (got {value:g})")
    return value


#: ``--ray [ADDRESS]`` on every command that runs many items (benchmarks, batch tidy/execute):
#: a bare ``--ray`` is spelled ``--ray=local`` before parsing (:func:`tidyscene.scale.
#: expand_ray_flag`), since click has no option with an optional value
RayOpt = typer.Option(None, "--ray", metavar="[ADDRESS]", help=(
    "Run one Ray task per item: without ADDRESS on a Ray instance started here with the "
    "machine's cores; with auto, ray://HOST:PORT or HOST:PORT on that cluster (docs/scale.md)."
))
#: the batch form's results folder (``tidy SCENE... --out DIR``, ``execute PLAN... --out DIR``)
BatchOutOpt = typer.Option(
    None, "--out", help="Batch: one output per input in DIR (with run.json and items.jsonl); "
    "a rerun into the same DIR skips the inputs already done."
)
#: The files of a run folder: ``execute -o RUN_DIR``, and each plan's folder of a batch.
RUN_RESULT, RUN_SCENE, RUN_VIDEO, RUN_WORLD, RUN_REPORT = (
    "result.json", "tidied.json", "run.mp4", "world.xml", "report.html"
)
