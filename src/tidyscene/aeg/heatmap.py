"""The activity heatmap: how relevant is each object of the house to "make coffee"?

The same judges as detection and planning, with ``wording="activity"``: the activity takes the
place of the carriable and every object of the house is the "place". The picture is drawn by
:func:`tidyscene.viz.floorplan.plot_heatmap`.
"""

from __future__ import annotations

from tidyscene.aeg.requests import Context
from tidyscene.judging import Judge
from tidyscene.scene.model import SceneGraph


def relevance(aeg: SceneGraph, activity: str, judge: Judge) -> dict[str, float]:
    """``object id -> 0-100`` relevance to ``activity`` for every object of the graph."""
    text = " ".join(activity.split())
    if not text:
        raise ValueError("the activity text is empty")
    ctx = Context(aeg, text)
    objs = list(aeg.objects)
    judged = judge.rate([ctx.activity_request(text, o) for o in objs])
    return {o.id: round(j.score, 2) for o, j in zip(objs, judged, strict=True)}
