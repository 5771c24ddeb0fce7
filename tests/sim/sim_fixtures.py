"""A small house for the simulator tests: two tables, a shelf, a tall cabinet and a cup."""

from __future__ import annotations

from tidyscene.aeg.results import Move, Plan
from tidyscene.scene.model import Box, Relation, Room, SceneGraph, SceneObject


def _obj(oid: str, cat: str, kind: str, center, extent) -> SceneObject:
    return SceneObject(id=oid, category=cat, room="kitchen_0", type=kind,
                       box=Box(center=center, extent=extent))


def small_scene() -> SceneGraph:
    """Tables 3 m apart in a 5 x 4 m room, a cup and a book on the first one."""
    objects = [
        _obj("table_a", "table", "receptacle", (1.0, 1.0, 0.375), (1.0, 0.6, 0.75)),
        _obj("table_b", "table", "receptacle", (4.0, 3.0, 0.375), (1.0, 0.6, 0.75)),
        _obj("counter", "counter", "receptacle", (4.2, 0.6, 0.45), (1.2, 0.6, 0.9)),
        # a wall cabinet: its top is out of reach, so it is built as an open container
        _obj("wall_cabinet", "top_cabinet", "receptacle", (4.35, 0.6, 1.9), (0.3, 0.9, 0.7)),
        _obj("plant", "plant", "other", (0.3, 3.6, 0.45), (0.4, 0.4, 0.9)),
        _obj("cup", "cup", "carriable", (0.9, 1.0, 0.80), (0.09, 0.09, 0.1)),
        _obj("book", "book", "carriable", (1.2, 1.1, 0.765), (0.16, 0.24, 0.03)),
    ]
    rels = []
    for c in ("cup", "book"):
        rels += [Relation(kind="on", source=c, target="table_a"),
                 Relation(kind="support", source="table_a", target=c)]
    return SceneGraph(name="small", rooms=[Room(id="kitchen_0", category="kitchen")],
                      objects=objects, relations=rels, source={"near_threshold": 1.0})


def plan_for(moves: list[tuple[str, str]], scene: SceneGraph | None = None) -> Plan:
    g = scene or small_scene()
    return Plan(aeg=g, judgements=[], moves=[
        Move(object=o, to=t, ranking=[t], **{"from": g.support_of(o)}) for o, t in moves])
