"""Errors the CLI turns into one clear line and a documented exit code.

Library code raises these instead of printing so that callers importing tidyscene can catch
them; the CLI maps each to an exit code (see :data:`EXIT_CODES`) and never shows a traceback.
"""

from __future__ import annotations


class TidysceneError(Exception):
    """Base of every error the CLI reports as one line."""

    exit_code = 1


class InputError(TidysceneError):
    """A file or argument the user gave is unusable.

    ``file`` and ``path`` (a JSON path such as ``$.objects[3].box.extent``) locate the problem
    so the message can point at it without a traceback. ``also`` carries the other problems
    of the same file, so that a user fixing a hand-written scene sees every one at once: the
    message then has one line per problem (the CLI prints each as its own error line).
    """

    exit_code = 2
    #: lines shown at most; the rest are counted in one closing line
    MAX_LINES = 50

    def __init__(
        self,
        problem: str,
        file: str | None = None,
        path: str | None = None,
        *,
        also: tuple[InputError, ...] | list[InputError] = (),
    ):
        self.problem = problem
        self.file = file
        self.path = path
        self.also = tuple(also)
        super().__init__(self.render())

    @property
    def problems(self) -> list[InputError]:
        """This problem and the others of the same input, in file order."""
        return [self, *self.also]

    def line(self) -> str:
        parts = [str(p) for p in (self.file, self.path) if p]
        where = ": ".join(parts)
        return f"{where}: {self.problem}" if where else self.problem

    def lines(self) -> list[str]:
        """One line per problem (at most MAX_LINES and a count of the rest)."""
        lines = [e.line() for e in self.problems]
        if len(lines) > self.MAX_LINES:
            more = len(lines) - self.MAX_LINES
            where = f"{self.file}: " if self.file else ""
            lines = [*lines[: self.MAX_LINES], f"{where}... and {more} more problems"]
        return lines

    def render(self) -> str:
        return "\n".join(self.lines())

    @classmethod
    def combine(cls, errors: list[InputError]) -> InputError:
        """One error carrying all of ``errors`` (at least one)."""
        first, *rest = errors
        return cls(first.problem, first.file, first.path, also=rest)


class ModelUnavailable(TidysceneError):
    """The model backend cannot be reached or loaded (server down, bad key, missing file)."""

    exit_code = 3


class ModelReplyError(TidysceneError):
    """The model kept answering in a form we cannot parse, even after a re-ask."""

    exit_code = 4


EXIT_CODES = {
    "ok": 0,
    "input": InputError.exit_code,
    "model_unavailable": ModelUnavailable.exit_code,
    "model_reply": ModelReplyError.exit_code,
    "interrupted": 130,
}
