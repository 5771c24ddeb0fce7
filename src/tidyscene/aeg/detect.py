"""Misplacement detection: every carriable judged on the receptacle it rests on.

One batch of requests (detection wording) goes to the judge, so a language-model judge can
batch or reuse prefixes as it likes. Misplaced means score <= threshold (the method's 50);
the result is in ascending score order because planning handles the worst-placed first.
"""

from __future__ import annotations

from collections.abc import Collection

from tidyscene.aeg.requests import Context
from tidyscene.aeg.results import Misplacement
from tidyscene.judging import TASK, Judge
from tidyscene.scene.model import SceneGraph

THRESHOLD = 50.0


def detect(
    aeg: SceneGraph,
    judge: Judge,
    threshold: float = THRESHOLD,
    *,
    task: str = TASK,
    objects: Collection[str] | None = None,
) -> list[Misplacement]:
    """Every carriable's judgement (or only those in ``objects``), ascending by score.

    ``objects`` lets a caller that needs a few verdicts (the verify stage asks only about the
    moved objects) avoid asking the judge about the whole house again: each request stands
    alone, so a subset's verdicts equal the same objects' verdicts in a full run."""
    ctx = Context(aeg, task)
    carriables = aeg.carriables
    if objects is not None:
        wanted = set(objects)
        carriables = [c for c in carriables if c.id in wanted]
    support: dict[str, str] = {}  # what aeg.support_of gives, for all at once (it scans)
    for r in aeg.relations:
        if r.kind == "on":
            support.setdefault(r.source, r.target)
    reqs = []
    for c in carriables:
        sup = support.get(c.id)
        place = ctx.index.get(sup) if sup else None
        reqs.append(ctx.request("detect", c, place))
    judged = judge.rate(reqs)
    out = [
        Misplacement(
            object=c.id,
            receptacle=support.get(c.id),
            score=j.score,
            misplaced=j.score <= threshold,
            analysis=j.analysis,
        )
        for c, j in zip(carriables, judged, strict=True)
    ]
    # ascending score; ties by id so the order never depends on file order
    return sorted(out, key=lambda m: (m.score, m.object))
