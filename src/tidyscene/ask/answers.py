"""Answers without a person at the terminal: an answers file, or a scene's truth file.

An **answers file** (YAML or JSON) maps objects to answers::

    golf_ball_3: garage_0-shelf_1   # an object id of the scene -> a receptacle id
    golf ball: garage shelf         # or the object in words -> a receptacle's unique name
    mug_2: leave                    # "leave it where it is"

(optionally under ``answers:``, headed by ``format: tidyscene.answers``). An object is found
by its id first, then by its words; a question the file cannot answer counts as "leave it".
Every receptacle the file names is checked against the scene before the first question: an
unknown one is an error naming the file and the field.

A **truth file** (``graph import ... --truth``, format ``tidyscene.truth``) answers as the
person who knows where everything belongs: "leave it" for an object already in a correct place,
else the first of the offered options that the truth counts correct, else the truth's first
correct receptacle (its own order: the episode's receptacle order, which knows nothing of the
judge). Why this is fair: the person picks a right answer when one is offered and names one
when none is; the method never sees which places the truth counts correct beyond the one
named, so an answer teaches it exactly what one sentence of the owner would.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tidyscene.ask.questions import LEAVE, Question
from tidyscene.errors import InputError
from tidyscene.scene.model import SceneGraph
from tidyscene.scene.truth import TRUTH_FORMAT, Truth, truth_from_data

ANSWERS_FORMAT = "tidyscene.answers"


def truth_answer(truth: Truth):
    """The answerer of a truth file (module docstring)."""
    by = truth.by_object()

    def answer(q: Question) -> str | None:
        item = by.get(q.object)
        if item is None:
            return None
        if not item.misplaced:
            return LEAVE
        offered = [o.receptacle for o in q.options if o.receptacle is not None]
        for r in offered:
            if r in item.correct:
                return r
        return item.correct[0] if item.correct else LEAVE

    return answer


def _mapping(data: Any, file: str) -> tuple[dict[str, str], str]:
    """The file's object -> answer mapping, and where it sits in the file."""
    if not isinstance(data, dict):
        raise InputError(f"expected a mapping of objects to answers, got {type(data).__name__}",
                         file=file, path="$")
    data = dict(data)
    fmt = data.pop("format", ANSWERS_FORMAT)
    if fmt != ANSWERS_FORMAT:
        raise InputError(f"'format' must be {ANSWERS_FORMAT!r} or {TRUTH_FORMAT!r} (got "
                         f"{fmt!r})", file=file, path="$.format")
    base = "$"
    if "answers" in data:
        extra = sorted(k for k in data if k not in ("answers", "version"))
        if extra:
            raise InputError(f"unknown field {extra[0]!r}", file=file, path=f"$.{extra[0]}")
        data, base = data["answers"], "$.answers"
        if not isinstance(data, dict):
            raise InputError(f"expected a mapping of objects to answers, got "
                             f"{type(data).__name__}", file=file, path=base)
    out: dict[str, str] = {}
    for k, v in data.items():
        if not isinstance(k, str) or not k.strip():
            raise InputError(f"an object must be an id or words, got {k!r:.40}", file=file,
                             path=base)
        if not isinstance(v, str) or not v.strip():
            raise InputError(f"expected a receptacle id, its name or 'leave', got {v!r:.40}",
                             file=file, path=f"{base}.{k}")
        out[k.strip()] = v.strip()
    return out, base


class FileAnswers:
    """The answerer of an answers file, bound to one scene (:meth:`bind`)."""

    def __init__(self, answers: dict[str, str], file: str, base: str = "$"):
        self.answers = answers
        self.file = file
        self.base = base
        self.resolved: dict[str, str] = {}

    def bind(self, g: SceneGraph) -> FileAnswers:
        """Check every answer against ``g`` (InputError naming the file and field)."""
        from tidyscene.prefs.store import resolve_receptacle

        base = self.base
        self.resolved = {}
        for k, v in self.answers.items():
            if v.lower() == LEAVE:
                self.resolved[k.lower()] = LEAVE
                continue
            try:
                self.resolved[k.lower()] = resolve_receptacle(g, v)
            except InputError as e:
                raise InputError(e.problem, file=self.file, path=f"{base}.{k}") from None
        return self

    def __call__(self, q: Question) -> str | None:
        got = self.resolved.get(q.object.lower())
        if got is None:
            got = self.resolved.get(q.name.lower())
        return got


def load_answers(path: str | Path, g: SceneGraph):
    """The answerer of ``path`` for scene ``g``: a truth file or an answers file."""
    from tidyscene.prefs.store import read_preferences_data
    from tidyscene.scene.truth import check_against

    file = str(path)
    data = read_preferences_data(path)
    if isinstance(data, dict) and data.get("format") == TRUTH_FORMAT:
        truth = truth_from_data(data, file)
        check_against(truth, set(g.index()), file)
        return truth_answer(truth)
    answers, base = _mapping(data, file)
    return FileAnswers(answers, file, base).bind(g)
