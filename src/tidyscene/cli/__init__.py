"""The ``tidyscene`` command: a thin shell over the library.

Each command group lives in its own module exposing ``register(app)``; this module only wires
them together and turns library errors into one line on stderr and a documented exit code
(2 bad input, 3 model unavailable, 4 unparseable model replies, 130 interrupted).
"""

from __future__ import annotations

import importlib
import subprocess
import sys

import click
import typer

from tidyscene.errors import TidysceneError

app = typer.Typer(
    name="tidyscene",
    help="Tidy a house from its 3D scene graph with a language model.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

# Command modules, in help order. Each defines ``register(app)``.
COMMAND_MODULES = (
    "graph", "build", "llm", "method", "prefer", "rank", "score", "prior", "bench", "viz",
    "execute",
)
_registered = False


def _register() -> None:
    global _registered
    if _registered:
        return
    for name in COMMAND_MODULES:
        importlib.import_module(f"tidyscene.cli.{name}").register(app)
    _registered = True


def main(argv: list[str] | None = None) -> None:
    _register()
    try:
        rv = app(args=argv, prog_name="tidyscene", standalone_mode=False)
    except click.exceptions.UsageError as e:
        e.show()
        sys.exit(2)
    except click.exceptions.Abort:
        print("tidyscene: interrupted", file=sys.stderr)
        sys.exit(130)
    except KeyboardInterrupt:
        print("tidyscene: interrupted; finished work is kept in the cache", file=sys.stderr)
        sys.exit(130)
    except TidysceneError as e:
        for line in str(e).splitlines() or [""]:  # several problems of one file: one line each
            print(f"tidyscene: error: {line}", file=sys.stderr)
        sys.exit(e.exit_code)
    except BrokenPipeError:
        sys.exit(0)
    sys.exit(rv if isinstance(rv, int) else 0)


def run_captured(argv: list[str]) -> subprocess.CompletedProcess:
    """:func:`main` in this process with stdout and stderr captured: what a user of the
    console script would see, for tests and notebooks. An exception that escapes ``main``
    (which a user would see as a traceback) comes back as exit code 1 with the traceback in
    stderr."""
    import contextlib
    import io
    import traceback

    out, err = io.StringIO(), io.StringIO()
    code = 0
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            main([str(a) for a in argv])
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else 1
        except BaseException:
            err.write("Traceback (most recent call last):\n" + traceback.format_exc())
            code = 1
    return subprocess.CompletedProcess(argv, code, out.getvalue(), err.getvalue())


if __name__ == "__main__":  # pragma: no cover
    main()
