"""Every carriable against every receptacle of the house: where could it go, and how sure.

``rank`` is detection and planning's scoring without the decision step: one batch of placement
requests (every carriable x every receptacle) and the detection verdict of each carriable's
current place, taken from :func:`tidyscene.aeg.detect.detect` itself so that ``misplaced`` is
exactly what ``detect`` decides with the same judge and threshold.
"""

from __future__ import annotations

from dataclasses import dataclass

from tidyscene.aeg.detect import THRESHOLD, detect
from tidyscene.aeg.requests import Context
from tidyscene.aeg.scoring import LMJudge
from tidyscene.judging import Judge
from tidyscene.prefs.judge import with_preferences
from tidyscene.scene.model import SceneGraph


@dataclass(frozen=True)
class ObjectRanking:
    object: str
    current: str | None  # receptacle it rests on; None on the floor
    misplaced: bool  # detect's verdict
    score: float  # detect's score of the current place (<= threshold means misplaced)
    scores: dict[str, float]  # receptacle id -> placement score, best first (ties by id)

    def as_dict(self) -> dict:
        return {
            "object": self.object,
            "current": self.current,
            "misplaced": self.misplaced,
            "score": self.score,
            "scores": dict(self.scores),
        }


def rank(
    aeg: SceneGraph, judge: Judge, threshold: float = THRESHOLD, *, task: str = "tidy the house"
) -> list[ObjectRanking]:
    """Rankings in detect's order (worst-placed first). A scene with preferences is judged as
    ``tidy`` judges it (:func:`tidyscene.prefs.judge.with_preferences`)."""
    judge = with_preferences(judge, aeg, language_model=isinstance(judge, LMJudge))
    found = detect(aeg, judge, threshold, task=task)
    ctx = Context(aeg, task)
    receptacles = aeg.receptacles
    reqs = [ctx.request("place", ctx.index[m.object], r) for m in found for r in receptacles]
    judged = judge.rate(reqs) if reqs else []
    out = []
    n = len(receptacles)
    for k, m in enumerate(found):
        row = {
            r.id: j.score for r, j in zip(receptacles, judged[k * n : (k + 1) * n], strict=True)
        }
        order = sorted(row, key=lambda rid: (-row[rid], rid))
        out.append(
            ObjectRanking(
                object=m.object,
                current=m.receptacle,
                misplaced=m.misplaced,
                score=m.score,
                scores={rid: row[rid] for rid in order},
            )
        )
    return out
