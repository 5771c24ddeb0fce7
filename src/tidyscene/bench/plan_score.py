"""A plan judged against the scene's ground truth: what ``tidyscene score`` prints.

Three questions a person asks of a plan before trusting it, each counted over the plan's moves
and the truth file's items (the importers write truth files, e.g. ``graph import housekeep
... --truth t.json``):

* of the objects it moves, how many were really misplaced (``moved_misplaced``);
* of its targets, how many are correct places for the object (``moved_correct``);
* how many misplaced objects it leaves misplaced (not moved, or moved to a wrong place).

It also checks the plan against its own judge: a move to a place the judge scored lower than
the object's current place (``worse_moves``) is a move no one should make. The current place's
placement score is the move's ``from_score`` when the plan recorded it, else the detection
score of the object (older plans).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from tidyscene.aeg.results import Plan
from tidyscene.scene.truth import Truth, check_against

#: verdict per carriable, in the order the report lists them
VERDICTS = (
    "fixed",  # misplaced, moved to a correct place
    "moved to a wrong place",  # misplaced, moved, target not correct
    "broken",  # was in a correct place, moved to a wrong one
    "moved, still correct",  # was correct, moved to another correct place
    "left misplaced (unsure)",  # misplaced, flagged but left in place: no clearly better place
    "left misplaced",  # misplaced, not moved
    "correct, left in place",
)


@dataclass
class ObjectScore:
    object: str
    category: str
    start: str | None
    to: str | None  # the plan's target, None when not moved
    correct: list[str]
    misplaced: bool  # by the truth
    verdict: str


@dataclass
class PlanScore:
    carriables: int
    misplaced: int  # by the truth
    moved: int
    moved_misplaced: int
    moved_correct: int
    fixed: int  # misplaced and moved to a correct place
    left_misplaced: int  # misplaced and still not in a correct place after the plan
    misplaced_after: int  # every carriable not in a correct place after the plan
    unsure: int
    worse_moves: int
    objects: list[ObjectScore] = field(default_factory=list)
    #: carriables of the plan's scene the truth says nothing about (not moved, not counted;
    #: TidyBot's truth, for one, holds only the objects to put away, not the seen examples)
    unscored: list[str] = field(default_factory=list)

    def rate(self, num: int, den: int) -> float | None:
        return round(num / den, 4) if den else None

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["rates"] = {
            "moved_misplaced": self.rate(self.moved_misplaced, self.moved),
            "moved_correct": self.rate(self.moved_correct, self.moved),
            "fixed_of_misplaced": self.rate(self.fixed, self.misplaced),
        }
        return d


def _verdict(misplaced: bool, moved: bool, correct_target: bool, unsure: bool) -> str:
    if moved:
        if misplaced:
            return "fixed" if correct_target else "moved to a wrong place"
        return "moved, still correct" if correct_target else "broken"
    if misplaced:
        return "left misplaced (unsure)" if unsure else "left misplaced"
    return "correct, left in place"


def worse_moves(plan: Plan) -> list[str]:
    """Objects the plan moves to a place its judge scored below the current one."""
    detected = {j.object: j.score for j in plan.judgements}
    out = []
    for m in plan.moves:
        here = m.from_score if m.from_score is not None else detected.get(m.object)
        there = m.scores.get(m.to)
        if here is not None and there is not None and there < here:
            out.append(m.object)
    return out


def score_plan(plan: Plan, truth: Truth, truth_file: str | None = None) -> PlanScore:
    """Score ``plan`` against ``truth`` (InputError naming the truth file if its ids are not
    the plan's scene)."""
    index = plan.aeg.index()
    check_against(truth, set(index), truth_file)
    from tidyscene.errors import InputError

    for i, item in enumerate(truth.items):
        here = plan.aeg.support_of(item.object)
        if here != item.start:
            raise InputError(
                f"{item.object!r} starts on {item.start!r} here but on {here!r} in the plan's "
                "scene: this truth belongs to another scene",
                file=truth_file,
                path=f"$.items[{i}].start",
            )
    moves = {m.object: m for m in plan.moves}
    held = truth.by_object()
    lacking = [o for o in moves if o not in held]
    if lacking:  # scoring the rest would print "moved 1 of 3" for a plan that moved 3
        shown = ", ".join(repr(o) for o in lacking[:5]) + (", ..." if len(lacking) > 5 else "")
        raise InputError(
            f"the plan moves {len(lacking)} object(s) this truth file says nothing about "
            f"({shown}), so its moves cannot be scored; give the truth file of the plan's "
            "scene", file=truth_file, path="$.items")
    unscored = [o.id for o in plan.aeg.carriables if o.id not in held]
    unsure = {u.object for u in plan.unsure}
    rows: list[ObjectScore] = []
    for item in truth.items:
        mv = moves.get(item.object)
        to = mv.to if mv is not None else None
        correct_target = to is not None and to in item.correct
        rows.append(
            ObjectScore(
                object=item.object,
                category=index[item.object].category,
                start=item.start,
                to=to,
                correct=list(item.correct),
                misplaced=item.misplaced,
                verdict=_verdict(item.misplaced, mv is not None, correct_target,
                                 item.object in unsure),
            )
        )
    count = {v: sum(1 for r in rows if r.verdict == v) for v in VERDICTS}
    moved = [r for r in rows if r.to is not None]
    return PlanScore(
        carriables=len(rows),
        misplaced=sum(r.misplaced for r in rows),
        moved=len(moved),
        moved_misplaced=sum(r.misplaced for r in moved),
        moved_correct=sum(r.to in r.correct for r in moved),
        fixed=count["fixed"],
        left_misplaced=count["moved to a wrong place"]
        + count["left misplaced (unsure)"]
        + count["left misplaced"],
        misplaced_after=sum(
            1 for r in rows if (r.to if r.to is not None else r.start) not in r.correct
        ),
        unsure=len(unsure),
        worse_moves=len(worse_moves(plan)),
        objects=rows,
        unscored=unscored,
    )


def aggregate(scores: list[PlanScore]) -> dict[str, Any]:
    """Sums over many plans (e.g. the episodes of a benchmark) and the pooled rates."""
    keys = ("carriables", "misplaced", "moved", "moved_misplaced", "moved_correct", "fixed",
            "left_misplaced", "misplaced_after", "unsure", "worse_moves")
    total = {k: sum(getattr(s, k) for s in scores) for k in keys}
    total["plans"] = len(scores)

    def rate(a: str, b: str) -> float | None:
        return round(total[a] / total[b], 4) if total[b] else None

    total["rates"] = {
        "moved_misplaced": rate("moved_misplaced", "moved"),
        "moved_correct": rate("moved_correct", "moved"),
        "fixed_of_misplaced": rate("fixed", "misplaced"),
    }
    return total
