"""Carrying out a plan: the tidied scene graph with every planned move done.

A move replaces the carriable's ``on`` edge (and the matching ``support`` half) and puts its
box on top of the target's box, so that plots and relation checks of the tidied graph see the
object where the plan says it is. Objects moved to the same receptacle are spread along its
top so they do not stack in one point.
"""

from __future__ import annotations

import math

from tidyscene.aeg.results import Plan
from tidyscene.errors import InputError
from tidyscene.scene.model import Box, Relation, SceneGraph


def apply_plan(plan: Plan, scene: SceneGraph | None = None, *,
               share_unmoved: bool = False) -> SceneGraph:
    """The graph with every move of ``plan`` done (a new graph; the input is unchanged).

    ``share_unmoved``: only the moved objects are copied, everything else is the input's own
    -- for a caller that reads the result and drops it (the verify stage: a deep copy of a
    10k-object house per round was most of its time); writing to it would change the input.
    """
    src = scene or plan.aeg
    g = src.model_copy() if share_unmoved else src.deep_copy()
    index = g.index()
    for i, mv in enumerate(plan.moves):
        for oid, what in ((mv.object, "object"), (mv.to, "target")):
            if oid not in index:
                raise InputError(f"plan {what} {oid!r} is not in the scene", path=f"$.moves[{i}]")
        if index[mv.to].type != "receptacle":
            raise InputError(f"plan target {mv.to!r} is not a receptacle", path=f"$.moves[{i}].to")
    moved = {mv.object: mv.to for mv in plan.moves}
    if share_unmoved:  # the moved objects are changed below: their own copies
        index.update({oid: index[oid].model_copy() for oid in moved})
        g.objects = [index[o.id] if o.id in moved else o for o in g.objects]
    relations = [
        r
        for r in g.relations
        if not (r.kind == "on" and r.source in moved)
        and not (r.kind == "support" and r.target in moved)
        and not (r.kind == "near" and (r.source in moved or r.target in moved))
    ]
    per_target: dict[str, int] = {}
    for mv in plan.moves:
        relations.append(Relation(kind="on", source=mv.object, target=mv.to))
        relations.append(Relation(kind="support", source=mv.to, target=mv.object))
        obj, tgt = index[mv.object], index[mv.to]
        k = per_target.get(mv.to, 0)
        per_target[mv.to] = k + 1
        obj.room = tgt.room
        if tgt.box is not None:
            ext = obj.box.extent if obj.box else (0.1, 0.1, 0.1)
            cx, cy, _ = tgt.box.center
            # spread along the target's longer side: 0, +d, -d, +2d, ...
            half = max(tgt.box.extent[0], tgt.box.extent[1]) / 2
            step = ((k + 1) // 2) * (1 if k % 2 else -1) * min(0.25, half / 3)
            along = (
                tgt.box.yaw if tgt.box.extent[0] >= tgt.box.extent[1] else tgt.box.yaw + math.pi / 2
            )
            x, y = cx + step * math.cos(along), cy + step * math.sin(along)
            obj.box = Box(
                center=(x, y, tgt.box.top + ext[2] / 2),
                extent=ext,
                yaw=obj.box.yaw if obj.box else 0.0,
                source=obj.box.source if obj.box else "estimated: placed by apply",
            )
    g.relations = relations
    g.meta = {**g.meta, "applied_plan": {"moves": len(plan.moves)}}
    return g
