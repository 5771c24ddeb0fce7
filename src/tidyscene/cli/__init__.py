"""The ``tidyscene`` command: a thin shell over the library.

Each command group lives in its own module exposing ``register(app)``; this module only wires
them together and turns library errors into one line on stderr and a documented exit code
(2 bad input, 3 model unavailable, 4 unparseable model replies, 130 interrupted).
"""

from __future__ import annotations

import os
import signal
import sys
import threading
from typing import Any

INTERRUPTED = (
    "tidyscene: interrupted; finished work is kept (model replies in the cache, benchmark items "
    "in --out), so a rerun resumes"
)


def _interrupted_while_starting(signum: int, frame: Any) -> None:
    """Ctrl-C while the command is still importing its modules: nothing has been done that
    could be kept or torn, so say so and stop at once. A KeyboardInterrupt raised inside an
    import would surface as a traceback (the console script's wrapper has no handler)."""
    try:
        sys.stderr.write(INTERRUPTED + "\n")
        sys.stderr.flush()
    except (AttributeError, OSError, ValueError):
        pass
    os._exit(130)


def _starting_as_the_command() -> bool:
    """Run as the ``tidyscene`` console script, from the main thread, with Ctrl-C at its
    default: only then is the start-up handler installed (importing this module as a library
    changes no signal disposition of the importer)."""
    return (os.path.basename(sys.argv[0] if sys.argv else "") == "tidyscene"
            and threading.current_thread() is threading.main_thread()
            and signal.getsignal(signal.SIGINT) is signal.default_int_handler)


if _starting_as_the_command():
    signal.signal(signal.SIGINT, _interrupted_while_starting)

import contextlib  # noqa: E402
import errno  # noqa: E402  (after the start-up handler: importing typer takes a while)
import importlib  # noqa: E402
import subprocess  # noqa: E402

import typer  # noqa: E402

from tidyscene.errors import InputError, TidysceneError  # noqa: E402

app = typer.Typer(
    name="tidyscene",
    help="Tidy a house from its 3D scene graph: a learned placement prior judges (offline, no "
    "language model by default); --llm adds a language model.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

# Command modules, in help order. Each defines ``register(app)``.
COMMAND_MODULES = (
    "graph", "build", "llm", "method", "prefer", "household", "rank", "score", "prior", "bench",
    "viz", "execute",
)
_registered = False


def _register() -> None:
    global _registered
    if _registered:
        return
    for name in COMMAND_MODULES:
        importlib.import_module(f"tidyscene.cli.{name}").register(app)
    _registered = True


def _kind(e: BaseException) -> str | None:
    """Which click exception ``e`` is, by class name, for click and for typer's own copy.

    typer 0.29 vendors click as ``typer._click`` and older typers use the ``click`` package:
    their exception classes differ but keep click's names, so matching names along the MRO
    serves both (and needs neither to be importable).
    """
    for cls in type(e).__mro__:
        root = cls.__module__.split(".")[0]
        if root in ("click", "typer") and cls.__name__ in (
            "NoArgsIsHelpError", "UsageError", "Abort", "Exit", "ClickException"
        ):
            return cls.__name__
    return None


def _say(line: str) -> None:
    from tidyscene.cli.common import one_line

    try:
        sys.stderr.write(one_line(line) + "\n")
        sys.stderr.flush()
    except (OSError, ValueError):  # stderr closed too: nothing left to tell
        pass


_interrupted: list[bool] = []


def _on_sigint(signum: int, frame: Any) -> None:
    """Remember the Ctrl-C, then raise KeyboardInterrupt as Python would.

    typer turns a KeyboardInterrupt into a bare exit code 130 (newer versions) or an Abort
    (older ones and click), so the flag is what tells :func:`main` to say what happened.
    """
    _interrupted.append(True)
    signal.default_int_handler(signum, frame)


def _install_sigint() -> None:
    if threading.current_thread() is threading.main_thread() and \
            signal.getsignal(signal.SIGINT) in (signal.default_int_handler,
                                                _interrupted_while_starting):
        signal.signal(signal.SIGINT, _on_sigint)


def _standard_streams() -> None:
    """A closed stdout or stderr (``2>&-``) becomes /dev/null, before anything is opened.

    Python sets ``sys.stderr`` to None when descriptor 2 is closed, so the first warning or
    progress line raised AttributeError (exit 1, no plan); and the next file the command
    opened would take descriptor 2, so anything a library wrote to "stderr" would land in the
    plan. Text that cannot be encoded in the streams' encoding (``PYTHONIOENCODING=ascii``
    with non-ASCII ids) is written escaped instead of stopping the command.
    """
    for fd in (0, 1, 2):
        try:
            os.fstat(fd)
        except OSError:
            with contextlib.suppress(OSError):
                null = os.open(os.devnull, os.O_RDWR)
                if null != fd:
                    os.dup2(null, fd)
                    os.close(null)
    for name, fd in (("stdout", 1), ("stderr", 2)):
        stream = getattr(sys, name)
        if stream is None:
            with contextlib.suppress(OSError):
                setattr(sys, name, open(fd, "w", encoding="utf-8", errors="backslashreplace",  # noqa: SIM115
                                        closefd=False))
        elif hasattr(stream, "reconfigure") and getattr(stream, "errors", "") == "strict" \
                and not _utf8(stream):
            with contextlib.suppress(Exception):
                stream.reconfigure(errors="backslashreplace")


def _utf8(stream: Any) -> bool:
    enc = (getattr(stream, "encoding", None) or "").lower().replace("_", "-")
    return enc in ("utf-8", "utf8")


def main(argv: list[str] | None = None) -> None:
    _standard_streams()
    try:
        _register()
    except KeyboardInterrupt:
        _say(INTERRUPTED)
        sys.exit(130)
    _install_sigint()
    try:
        _check_environment()
        from tidyscene.scale import expand_ray_flag

        args = expand_ray_flag(list(sys.argv[1:] if argv is None else argv))
        rv = app(args=args, prog_name="tidyscene", standalone_mode=False)
    except SystemExit as e:
        # typer and click answer a closed stdout with exit 1 after swapping in this wrapper
        if e.code == 1 and type(sys.stdout).__name__ == "PacifyFlushWrapper":
            _quiet_stdout()
            sys.exit(0)
        raise
    except KeyboardInterrupt:
        _say(INTERRUPTED)
        sys.exit(130)
    except TidysceneError as e:
        # several problems of one file: one line each; a newline inside data stays escaped
        for line in (e.lines() if isinstance(e, InputError) else [str(e)]):
            _say(f"tidyscene: error: {line}")
        sys.exit(e.exit_code)
    except OSError as e:
        if e.errno != errno.EPIPE:
            raise
        # ``tidyscene ... | head``: the reader stopped reading; that is not a failure
        _quiet_stdout()
        sys.exit(0)
    except Exception as e:
        kind = _kind(e)
        if kind is None:
            raise
        if kind == "Exit":
            sys.exit(getattr(e, "exit_code", 0))
        if kind == "Abort":  # click's name for Ctrl-C (and EOF at a prompt)
            _say(INTERRUPTED)
            sys.exit(130)
        if kind == "NoArgsIsHelpError":  # bare ``tidyscene`` or ``tidyscene graph``: the help
            ctx = getattr(e, "ctx", None)
            if ctx is not None:
                sys.stderr.write(ctx.get_help() + "\n")
            sys.exit(2)
        ctx = getattr(e, "ctx", None)
        where = ctx.command_path if ctx is not None else "tidyscene"
        msg = e.format_message() if hasattr(e, "format_message") else str(e)
        hint = f" (see: {where} --help)" if kind == "UsageError" else ""
        _say(f"{where}: error: {msg}{hint}")
        sys.exit(2)
    if _interrupted:
        _say(INTERRUPTED)
        sys.exit(130)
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


def _check_environment() -> None:
    """Settings read from the environment are checked at start, whichever backend runs."""
    from tidyscene.llm import default_timeout
    from tidyscene.llm.llamacpp import threads_setting

    threads_setting()
    default_timeout()


def _quiet_stdout() -> None:
    """After a closed pipe (``tidyscene ... | head``), keep the exit flush from failing again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


if __name__ == "__main__":  # pragma: no cover
    main()
