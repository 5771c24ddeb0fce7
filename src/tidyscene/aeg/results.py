"""What detection and planning return: the plan file that ``plot``/``report``/``apply`` read.

The plan embeds the AEG it was made from so that a plan file alone can be drawn, reported and
traced back to every model reply (the AEG's ``provenance``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from tidyscene.scene.model import SceneGraph

PLAN_FORMAT = "tidyscene.plan"
#: receptacles kept in a move's ranking (what NDCG@1..8 reads)
RANKING_SIZE = 8
PLAN_VERSION = 1


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Misplacement(_Model):
    """A carriable judged on its current receptacle; ``misplaced`` when score <= threshold."""

    object: str
    receptacle: str | None
    score: float
    misplaced: bool
    analysis: str | None = None


class Candidate(_Model):
    receptacle: str
    score: float


class PassedOver(_Model):
    """A place the judge ranked above a move's target that the safe-move rules took out."""

    receptacle: str
    score: float
    rule: str = Field(description="why the safe-move rules did not take it, in words")


class Move(_Model):
    object: str
    from_: str | None = Field(None, alias="from")
    to: str
    ranking: list[str] = Field(description="receptacle ids, best first, at most 8")
    candidates: list[Candidate] = Field(
        default_factory=list, description="the top-k given to the decision"
    )
    scores: dict[str, float] = Field(
        default_factory=dict,
        description="placement scores of the ranking and candidates (of every receptacle with "
        "--all-scores)",
    )
    analysis: str | None = None
    from_score: float | None = Field(
        None, description="placement score of the place it is moved from (safe moves)"
    )
    passed_over: list[PassedOver] = Field(
        default_factory=list,
        description="places the judge ranked above the target that the safe-move rules took "
        "out, best first, each with the rule's reason (empty: the target is the judge's best)",
    )
    decided_by: str | None = Field(
        None,
        description="'judge' (its best stood: no other candidate within the decision margin), "
        "'writer' (the language model chose among the candidates within the margin) or "
        "'fallback' (the writer's reply named no candidate, twice: the judge's best taken)",
    )

    model_config = ConfigDict(extra="forbid", populate_by_name=True)


class Unsure(_Model):
    """A flagged carriable left where it is: no place is clearly better than its current one
    (by the judge, with the safety margin), or every better place is one the run would flag."""

    object: str
    receptacle: str | None
    score: float = Field(description="placement score of its current place")
    best: str | None = Field(None, description="the best other receptacle the judge found")
    best_score: float | None = None
    reason: str


class Plan(_Model):
    format: str = PLAN_FORMAT
    version: int = PLAN_VERSION
    aeg: SceneGraph
    judgements: list[Misplacement] = Field(description="every carriable, ascending score")
    moves: list[Move]
    unsure: list[Unsure] = Field(
        default_factory=list, description="flagged, but left in place (no clearly better place)"
    )
    settings: dict[str, Any] = Field(default_factory=dict)
    usage: dict[str, Any] = Field(default_factory=dict)

    @property
    def misplaced(self) -> list[Misplacement]:
        return [j for j in self.judgements if j.misplaced]

    def summary(self) -> dict[str, Any]:
        """The ``tidy --json`` result."""
        return {
            "misplaced": [
                {"object": m.object, "receptacle": m.receptacle, "score": m.score}
                for m in self.misplaced
            ],
            "moves": [
                {
                    "object": m.object,
                    "from": m.from_,
                    "to": m.to,
                    "ranking": m.ranking[:RANKING_SIZE],
                    "analysis": m.analysis,
                    "from_score": m.from_score,
                    "to_score": m.scores.get(m.to),
                    "decided_by": m.decided_by,
                }
                for m in self.moves
            ],
            "unsure": [u.model_dump(mode="json") for u in self.unsure],
            "questions": self.questions(),
            "usage": self.usage,
        }

    def questions(self) -> dict[str, int]:
        """What ``--ask`` asked before this plan was made (0 each when it did not ask)."""
        q = self.usage.get("questions") or {}
        return {k: int(q.get(k, 0)) for k in ("asked", "answered", "leave")}


def save_plan(plan: Plan, path: str | Path) -> None:
    from tidyscene.scene.io import dump_json

    dump_json(plan.model_dump(mode="json", by_alias=True), path, plain=True)


def load_plan(path: str | Path) -> Plan:
    """The plan file at ``path``, checked (:func:`plan_from_data`); every command that reads a
    plan (``apply``, ``score``, ``plot``/``report``, ``execute``) reads it here. Errors name the
    file and the JSON path (exit 2 in the CLI)."""
    from tidyscene.errors import InputError
    from tidyscene.scene.io import read_json
    from tidyscene.scene.model import FORMAT

    file = str(path)
    data = read_json(path)
    fmt = data.get("format") if isinstance(data, dict) else None
    if fmt != PLAN_FORMAT:
        hint = " (a scene graph: make a plan with `tidyscene tidy` first)" if fmt == FORMAT else ""
        raise InputError(f"not a plan file: 'format' must be {PLAN_FORMAT!r} (got {fmt!r}){hint}",
                         file=file, path="$.format")
    return plan_from_data(data, file)


def plan_from_data(data: Any, file: str | None = None) -> Plan:
    """Validate a plan read from JSON: its version, its fields, then :func:`check_plan`."""
    from tidyscene.errors import InputError
    from tidyscene.scene.io import validate_model
    from tidyscene.scene.model import FORMAT

    if not isinstance(data, dict):
        raise InputError(f"expected a JSON object, got {type(data).__name__}", file=file, path="$")
    ver = data.get("version")
    if type(ver) is not int or ver != PLAN_VERSION:  # ``true == 1`` in Python
        raise InputError(f"unsupported plan version {data.get('version')!r}; this tidyscene "
                         f"reads version {PLAN_VERSION}", file=file, path="$.version")
    aeg = data.get("aeg")
    if isinstance(aeg, dict) and aeg.get("format") != FORMAT:
        raise InputError(f"'format' must be {FORMAT!r} (got {aeg.get('format')!r})",
                         file=file, path="$.aeg.format")
    return check_plan(validate_model(Plan, data, file), file)


def check_plan(plan: Plan, file: str | None = None) -> Plan:
    """The one set of checks of a plan, the same for a file and for a plan made in code; the
    plan with its scene's relations completed (both halves of every on/support pair).

    Its AEG's references hold; every judgement and move names existing objects; a move targets
    a receptacle, never moves an object onto itself nor an object twice (it would end up on two
    receptacles), and its ``from`` (when given) is where the plan's scene has the object -- what
    ``apply`` needs to write a scene ``graph check`` accepts, and what ``execute`` needs to know
    which moves are real.
    """
    from tidyscene.errors import InputError
    from tidyscene.scene.io import check_references, complete_relations

    try:
        check_references(plan.aeg, file)
    except InputError as e:  # re-anchor the paths inside the plan
        raise InputError.combine([
            InputError(x.problem, file=file, path="$.aeg" + (x.path or "$")[1:])
            for x in e.problems
        ]) from None
    aeg = complete_relations(plan.aeg)
    ids = aeg.index()
    for i, j in enumerate(plan.judgements):
        if j.object not in ids:
            raise InputError(f"unknown object id {j.object!r}", file=file,
                             path=f"$.judgements[{i}].object")
    moved: dict[str, int] = {}
    for i, m in enumerate(plan.moves):
        for field, oid in (("object", m.object), ("to", m.to)):
            if oid not in ids:
                raise InputError(f"unknown object id {oid!r}", file=file,
                                 path=f"$.moves[{i}].{field}")
        if m.object == m.to:
            raise InputError(f"moves {m.object!r} onto itself", file=file, path=f"$.moves[{i}]")
        if m.object in moved:  # done twice, the object would end up on two receptacles
            raise InputError(f"moves {m.object!r} twice (first at $.moves[{moved[m.object]}])",
                             file=file, path=f"$.moves[{i}]")
        moved[m.object] = i
        if ids[m.to].type != "receptacle":
            raise InputError(f"target {m.to!r} is not a receptacle ({ids[m.to].type})",
                             file=file, path=f"$.moves[{i}].to")
        now = aeg.support_of(m.object)
        if m.from_ is not None and m.from_ != now:
            where = f"on {now!r}" if now else "on nothing"
            raise InputError(f"says {m.object!r} is on {m.from_!r}, but the plan's scene has it "
                             f"{where}", file=file, path=f"$.moves[{i}].from")
    return plan.model_copy(update={"aeg": aeg})
