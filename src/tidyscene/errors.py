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
    so the message can point at it without a traceback.
    """

    exit_code = 2

    def __init__(self, problem: str, file: str | None = None, path: str | None = None):
        self.problem = problem
        self.file = file
        self.path = path
        super().__init__(self.render())

    def render(self) -> str:
        parts = [str(p) for p in (self.file, self.path) if p]
        where = ": ".join(parts)
        return f"{where}: {self.problem}" if where else self.problem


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
