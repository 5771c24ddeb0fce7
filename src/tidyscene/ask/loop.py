"""Ask when unsure: a stage before the plan that asks at most N questions and learns from them.

The loop, over the scene graph::

    plan the scene (the normal tidy) -> open objects (unsure ones, moves with little lead)
    -> the most valuable question (tidyscene.ask.questions) -> answer(question)
    -> the answer becomes a correction, exactly as ``prefer`` stores one
    -> plan again with it ... at most N times -> the last plan is the plan

Each answer is used at once: the preference judge pins the object (to the answer, or where
it is for "leave it") and pulls the objects like it towards the answer, so the next plan --
and the next question -- already follow it. With ``household`` every answer is also added to
the household memory and handed to ``remember`` at once (the CLI writes the file then), so
later tidy-ups of the house start from it and an interrupted session keeps what was said.

``answer(question) -> choice`` is the one thing a front end provides: the terminal, a file of
answers, a truth file, a speech interface. A choice is a receptacle id of the scene,
:data:`~tidyscene.ask.questions.LEAVE`, or None (no answer: counted as "leave it", and the
object is not asked about again in this run). Raising :class:`StopAsking` ends the questions
(the plan is made with the answers so far).

With N = 0 (or nothing open) this is exactly the normal ``tidy``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

from tidyscene.ask.household import Household, entry_for
from tidyscene.ask.questions import (
    LEAVE,
    RULES,
    AskParams,
    Question,
    choose,
    open_objects,
    question,
)
from tidyscene.errors import InputError
from tidyscene.scene.model import SceneGraph

Answerer = Callable[[Question], "str | None"]


class StopAsking(Exception):  # noqa: N818 -- a request, not a failure
    """Raised by an answerer to end the questions (e.g. Ctrl-D at the terminal)."""


@dataclass
class Asked:
    question: Question
    answer: str  # a receptacle id or LEAVE
    answered: bool  # False: the answerer had no answer (counted as "leave it")
    #: where the draft asked about would have left the object: its move's target, else where
    #: it is (None: on no receptacle) -- what the question changed, for whoever measures it
    planned: str | None = None

    def as_dict(self) -> dict[str, Any]:
        return {**self.question.as_dict(), "answer": self.answer, "answered": self.answered,
                "planned": self.planned}


@dataclass
class Asking:
    """What the stage needs besides the scene and the models."""

    n: int
    answer: Answerer
    rule: str = "value"
    params: AskParams = field(default_factory=AskParams)
    seed: int = 0
    #: the household memory to extend (answers are added as they come), and what to do with
    #: it after each answer (the CLI writes the file)
    household: Household | None = None
    remember: Callable[[Household], None] | None = None

    def __post_init__(self) -> None:
        if self.n < 0:
            raise InputError(f"--ask {self.n}: the number of questions must be >= 0")
        if self.rule not in RULES:
            raise InputError(f"the question rule must be one of {', '.join(RULES)}, got "
                             f"{self.rule!r}")


def apply_answer(g: SceneGraph, q: Question, choice: str) -> SceneGraph:
    """``g`` taught the answer: a correction of the object (for "leave it": where it is)."""
    from tidyscene.prefs.store import prefer

    target = q.here if choice == LEAVE else choice
    if target is None:  # "leave it" for an object on no receptacle: nothing to pin it to
        return g
    return prefer(g, q.object, target)


def check_choice(g: SceneGraph, q: Question, choice: str | None) -> str | None:
    """The answerer's choice, checked: a receptacle id of ``g``, LEAVE, or None."""
    if choice is None or choice == LEAVE:
        return choice
    idx = g.index()
    if choice not in idx or idx[choice].type != "receptacle":
        raise InputError(f"the answer to the question about {q.object!r} names {choice!r}, "
                         "which is not a receptacle of the scene")
    return LEAVE if choice == q.here else choice


class _Kept:
    """The run's judge, its judgements kept for the loop: each draft plan asks the same
    (object, place) questions again, and only the preferences' part of a score changes.
    Everything else (name, parts, place table) is the judge's own."""

    def __init__(self, base):
        self.base = base
        self.kept: dict = {}

    def __getattr__(self, name: str):
        return getattr(self.base, name)

    def rate(self, requests):
        new = [r for r in dict.fromkeys(requests) if r not in self.kept]
        if new:
            self.kept.update(zip(new, self.base.rate(new), strict=True))
        return [replace(self.kept[r]) for r in requests]


def tidy_asking(scene: SceneGraph, models, settings, asking: Asking, **tidy_kw: Any):
    """The Plan of ``scene`` after at most ``asking.n`` questions (module docstring); the plan's
    ``usage["questions"]`` says what was asked and answered."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.profiles import Profile
    from tidyscene.aeg.scoring import LMJudge
    from tidyscene.prefs.judge import with_preferences

    judge = models.judge if isinstance(models, Profile) else models[1]
    base = judge  # the run's judge, its judgements kept: what the calibration reads of it
    if asking.n > 0 and not isinstance(judge, LMJudge):  # a language model has its cache
        base = _Kept(judge)
        models = (replace(models, judge=base) if isinstance(models, Profile)
                  else (models[0], base))
    task = getattr(settings, "task", None) or "tidy the house"
    progress = tidy_kw.pop("progress", True)
    explain = tidy_kw.pop("explain", True)

    def plan_of(g: SceneGraph, final: bool):
        # drafts between answers are read by the loop only: not explained
        return tidy(g, models, settings, progress=progress and final,
                    explain=explain and final, **tidy_kw)

    p = plan_of(scene, asking.n == 0)
    asked: list[Asked] = []
    stopped = False
    for turn in range(asking.n):
        g = p.aeg
        found = [o for o in open_objects(p, g, asking.params, base, task)
                 if o.object not in {a.question.object for a in asked}]
        pick = choose(g, found, asking.rule, asking.params, seed=asking.seed, turn=turn)
        if pick is None:
            break
        wrapped = with_preferences(judge, g, language_model=isinstance(judge, LMJudge))
        q = question(g, pick, wrapped, asking.params, task)
        try:
            raw = asking.answer(q)
        except StopAsking:
            stopped = True
            break
        choice = check_choice(g, q, raw)
        planned = next((m.to for m in p.moves if m.object == q.object), g.support_of(q.object))
        asked.append(Asked(q, choice or LEAVE, choice is not None, planned))
        g = apply_answer(g, q, choice or LEAVE)
        target = q.here if choice == LEAVE else choice
        if asking.household is not None and target is not None:  # what was said, not a gap
            asking.household.remember(entry_for(g, q.object, target, leave=choice == LEAVE))
            if asking.remember is not None:
                asking.remember(asking.household)
        p = plan_of(g, turn == asking.n - 1)
    if "texts" not in p.usage and explain:  # the loop stopped early: explain the last draft
        p = plan_of(p.aeg, True)
    p.usage["questions"] = questions_record(asked, asking, stopped)
    return p


def questions_record(asked: list[Asked], asking: Asking, stopped: bool) -> dict[str, Any]:
    """The plan's ``usage["questions"]``: counts, then each question and its answer."""
    return {
        "asked": len(asked),
        "answered": sum(a.answered for a in asked),
        "leave": sum(a.answer == LEAVE for a in asked),
        "limit": asking.n,
        "rule": asking.rule,
        "stopped": stopped,
        "items": [a.as_dict() for a in asked],
    }
