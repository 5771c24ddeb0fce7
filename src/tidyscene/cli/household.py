"""``--ask``, ``--answers``, ``--household`` of ``tidy`` / ``plan`` / ``rank``, and
``tidyscene household show|forget``: thin, the work is in :mod:`tidyscene.ask`."""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import typer

from tidyscene.cli.common import JsonOpt, console, err_console, print_json, safe
from tidyscene.errors import InputError

AskOpt = typer.Option(
    None, "--ask", min=0,
    help="Before planning, ask at most N questions about the objects the judge is least sure "
    "of (at the terminal, or from --answers); each answer is a correction, as `prefer` stores "
    "one, and with --household it is remembered for later tidy-ups (docs/ask.md).",
)
AnswersOpt = typer.Option(
    None, "--answers",
    help="Answer the questions from a file instead of the terminal: YAML/JSON, object id or "
    "words -> receptacle id, its name, or 'leave'; or a truth file from `graph import "
    "--truth` (answers with a correct receptacle, docs/ask.md).",
)
HouseholdOpt = typer.Option(
    None, "--household",
    help="The household memory (YAML): what earlier answers in this house taught, added to "
    "the scene's preferences; with --ask every new answer is written to it at once. Created "
    "if missing.",
)



@dataclass(frozen=True)
class AskOptions:
    """What ``--ask``, ``--answers`` and ``--household`` say, as given (None: not given);
    :meth:`request` checks them."""

    n: int | None = None
    answers: Path | None = None
    household: Path | None = None

    @property
    def given(self) -> bool:
        return any(v is not None for v in (self.n, self.answers, self.household))

    def outputs(self) -> dict[str, tuple[Path | None, str]]:
        """The files these options write, for :func:`tidyscene.outputs.check_outputs`."""
        return {"--household": (self.household, "file")}

    def request(self) -> AskRequest:
        return ask_request(self.n, self.answers, self.household)


_ASK_PARAMS = {"n": AskOpt, "answers": AnswersOpt, "household": HouseholdOpt}
_ASK_TYPES = {"n": int | None, "answers": Path | None, "household": Path | None}


def ask_options(*names: str) -> Callable:
    """The command takes the asking options ``names`` (``n``: ``--ask``, ``answers``,
    ``household``; all three if none named) as ``asks``, one :class:`AskOptions`."""
    import inspect

    from tidyscene.cli.options import grouped

    params = [inspect.Parameter(n, inspect.Parameter.KEYWORD_ONLY, default=_ASK_PARAMS[n],
                                annotation=_ASK_TYPES[n]) for n in (names or _ASK_PARAMS)]
    return grouped("asks", params, lambda v: AskOptions(**v))


household_app = typer.Typer(
    help="The household memory of `--ask`: what it learned, and undoing it.",
    no_args_is_help=True,
)


@dataclass
class AskRequest:
    """The CLI's asking options, checked before any model loads."""

    n: int | None
    answers: Path | None
    household: Path | None
    memory: Any = None  # tidyscene.ask.household.Household

    @property
    def asks(self) -> bool:
        return self.n is not None


def ask_request(n: int | None, answers: Path | None, household: Path | None) -> AskRequest:
    """Check the options (one-line errors, exit 2) and read the household file."""
    from tidyscene.ask.household import load_household

    if answers is not None and n is None:
        raise InputError("--answers answers the questions of --ask N: give --ask too")
    if n is not None and answers is None and not sys.stdin.isatty():
        raise InputError("--ask needs a terminal to ask in (stdin is not one); give the "
                         "answers with --answers FILE")
    if answers is not None and not Path(answers).exists():
        raise InputError("no such file", file=str(answers))
    req = AskRequest(n, answers, household)
    if household is not None:
        req.memory = load_household(household)
    return req


def with_memory(g, req: AskRequest):
    """``g`` with the household memory added to its preferences."""
    if req.memory is None:
        return g
    from tidyscene.ask.household import with_household

    return with_household(g, req.memory)


def _read(prompt: str) -> str:
    """One line from stdin, the prompt on stderr (stdout stays for --json)."""
    sys.stderr.write(prompt)
    sys.stderr.flush()
    line = sys.stdin.readline()
    if not line:
        raise EOFError
    return line.rstrip("\n")


def _write(text: str) -> None:
    sys.stderr.write(text)
    sys.stderr.flush()


def asking_for(g, req: AskRequest):
    """The :class:`~tidyscene.ask.loop.Asking` of the request for scene ``g``."""
    from tidyscene.ask.answers import load_answers
    from tidyscene.ask.household import add_to_household
    from tidyscene.ask.loop import Asking
    from tidyscene.ask.terminal import terminal_answerer

    answer = (load_answers(req.answers, g) if req.answers is not None
              else terminal_answerer(g, _read, _write))
    remember = None
    if req.household is not None:
        path = req.household

        def remember(h) -> None:
            # the newest answer added to the file as it is now (under its lock): answers
            # another tidy-up of the house gave meanwhile are kept, and counted
            h.answers = add_to_household(path, h.answers[-1]).answers

    return Asking(n=req.n or 0, answer=answer, household=req.memory, remember=remember)


def questions_line(q: dict[str, Any], req: AskRequest) -> str:
    kept = (f"; remembered in {safe(req.household)} ({len(req.memory.latest())} answers)"
            if req.household is not None and req.memory is not None else "")
    return (f"asked {q['asked']} question(s): {q['answered']} answered, {q['leave']} left "
            f"where they are{kept}")


@household_app.command("show")
def show_cmd(
    file: Path = typer.Argument(..., help="Household file."),
    json_out: bool = JsonOpt,
) -> None:
    """What the household memory holds: one line per object, the latest answer."""
    from tidyscene.ask.household import load_household

    h = load_household(file, missing_ok=False)
    rows = h.latest()
    if json_out:
        print_json({"file": str(file), "answers": [a.to_data() for a in rows]})
        return
    if not rows:
        console.print(f"{safe(file)}: nothing learned yet")
        return
    from rich.table import Table

    t = Table(title=f"{safe(file)}: {len(rows)} object(s) learned", title_justify="left")
    for col in ("object", "belongs on", "room", "answer", "asked in"):
        t.add_column(col, overflow="fold")
    for a in rows:
        t.add_row(safe(a.object), f"{safe(a.receptacle_category.replace('_', ' '))} "
                  f"[dim]{safe(a.receptacle)}[/dim]", safe(a.room_category or "-"),
                  "leave it where it is" if a.leave else "there",
                  f"{safe(a.scene or '-')} [dim]{safe(a.object_id or '')}[/dim]")
    console.print(t)


@household_app.command("forget")
def forget_cmd(
    file: Path = typer.Argument(..., help="Household file (rewritten atomically)."),
    obj: str = typer.Argument(..., metavar="OBJECT",
                              help="The object in words, or the id of the object asked."),
    json_out: bool = JsonOpt,
) -> None:
    """Undo what the memory learned about OBJECT."""
    from tidyscene.ask.household import load_household, update_household

    load_household(file, missing_ok=False)  # a missing or bad file: its one-line error
    gone: list = []

    def change(h):
        gone.extend(h.forget(obj))
        if not gone:
            known = ", ".join(sorted({a.object for a in h.answers})[:12]) or "nothing"
            raise InputError(f"nothing learned about {obj!r} (it knows: {known})",
                             file=str(file))
        return h

    h = update_household(file, change)
    if json_out:
        print_json({"file": str(file), "forgot": [a.to_data() for a in gone],
                    "answers": len(h.latest())})
        return
    console.print(f"{safe(file)}: forgot {len(gone)} answer(s) about {safe(obj)}; "
                  f"{len(h.latest())} object(s) still learned")
    err_console.print("[dim]the next tidy-up judges it without them[/dim]")


def register(app: typer.Typer) -> None:
    app.add_typer(household_app, name="household")
